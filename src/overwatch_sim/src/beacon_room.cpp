#include "overwatch/sim/beacon_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry2d.hpp"

namespace overwatch::sim {
namespace {

// Nearest hit of the ray against the segments (+inf: none).
double Nearest(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
               const std::vector<const std::vector<Segment>*>& lists) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const std::vector<Segment>* list : lists) {
    for (const Segment& s : *list) {
      if (const auto t = geo::RaySegment(origin, dir, s.a, s.b)) nearest = std::min(nearest, *t);
    }
  }
  return nearest;
}

}  // namespace

BeaconSideRoom MeasureBeaconSideRoom(const Arena& arena, double depth_m) {
  const Eigen::Vector2d out = geo::Direction(arena.endpoint.facing_rad);
  const Eigen::Vector2d ccw = geo::Direction(arena.endpoint.facing_rad + geo::kPi / 2);
  const std::vector<Segment> border = arena.BorderWalls();
  const std::vector<const std::vector<Segment>*> lists{&border, &arena.cover, &arena.obstacles};
  BeaconSideRoom room{std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
  const int steps = std::max(1, static_cast<int>(std::ceil(depth_m / kBeaconRoomStepM - 1e-9)));
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Vector2d from = arena.endpoint.at + std::min(k * kBeaconRoomStepM, depth_m) * out;
    room.ccw_m = std::min(room.ccw_m, Nearest(from, ccw, lists));
    room.cw_m = std::min(room.cw_m, Nearest(from, -ccw, lists));
  }
  return room;
}

}  // namespace overwatch::sim
