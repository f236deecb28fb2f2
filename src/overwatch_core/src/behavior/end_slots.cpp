#include "overwatch/core/behavior/end_slots.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "overwatch/util/require.hpp"

namespace overwatch::behavior {
namespace {

Eigen::Vector2d Ray(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 1e-12 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Nearest teammate to the point (+inf without any).
double Room(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& mates) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& mate : mates) nearest = std::min(nearest, (p - mate).norm());
  return nearest;
}

// Nearest teammate to the way self -> staging -> slot.
double PathRoom(const Eigen::Vector2d& self, const Eigen::Vector2d& staging,
                const Eigen::Vector2d& slot, const std::vector<Eigen::Vector2d>& mates) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& mate : mates) {
    nearest = std::min(
        {nearest, DistanceToSegment(mate, self, staging), DistanceToSegment(mate, staging, slot)});
  }
  return nearest;
}

double SlotArc(double radius_m, double body_radius_m) {
  return std::max(radius_m - kArcMarginM, 2.0 * body_radius_m);
}

// How far along the wall a body centre may be on a side with this much room.
double Lateral(double room_m, double body_radius_m) { return room_m - body_radius_m - kWallGapM; }

// The widest angle from the facing direction whose slot (at `arc`) keeps a body and kWallGapM
// from what ends the wall `room_m` along it; `half_fan` when that is no limit.
double SideLimit(double room_m, double arc_m, double body_radius_m, double half_fan) {
  if (!std::isfinite(room_m)) return half_fan;
  const double lateral = Lateral(room_m, body_radius_m);
  if (lateral <= 0) return 0.0;
  return std::min(half_fan, std::asin(std::min(1.0, lateral / arc_m)));
}

// The approach of a slot at angle a (from the facing direction): kApproachM further out, or less
// where the staging point would come closer than a body and kWallGapM to the side's end.
double Approach(double a, double arc_m, const SideRoom& room, double body_radius_m) {
  const double side_room = a > 0 ? room.ccw_m : room.cw_m;
  const double s = std::abs(std::sin(a));
  if (!std::isfinite(side_room) || s < 1e-9) return kApproachM;
  return std::clamp(Lateral(side_room, body_radius_m) / s - arc_m, 0.0, kApproachM);
}

double HalfFan(double arc_m, double body_radius_m) {
  // A slot at angle a from the facing direction is arc*cos(a) in front of the wall plane.
  return std::min(kMaxFanRad, std::acos(std::min(1.0, (body_radius_m + kWallGapM) / arc_m)));
}
}  // namespace

double TeamEndpointRadius(double base_m, std::size_t team_size) {
  assert(team_size >= 2);
  return base_m + kRadiusPerRobotM * static_cast<double>(team_size - 2);
}

Eigen::Vector2d EndSpot::At(const Eigen::Vector2d& endpoint) const {
  return endpoint + arc_m * Ray(angle_rad);
}

Eigen::Vector2d EndSpot::StagingAt(const Eigen::Vector2d& endpoint) const {
  return endpoint + (arc_m + approach_m) * Ray(angle_rad);
}

double EndZoneDepth(double radius_m, double body_radius_m) {
  const double arc = SlotArc(radius_m, body_radius_m);
  return (arc + kApproachM) * std::cos(HalfFan(arc, body_radius_m)) + body_radius_m;
}

std::vector<EndSpot> EndSlots(const EndGeometry& g) {
  const double arc = SlotArc(g.radius_m, g.body_radius_m);
  // A slot at angle a is arc*sin(a) along the wall from the beacon.
  const double half_fan = HalfFan(arc, g.body_radius_m);
  const double hi = SideLimit(g.side_room.ccw_m, arc, g.body_radius_m, half_fan);
  const double lo = -SideLimit(g.side_room.cw_m, arc, g.body_radius_m, half_fan);
  const double centre = 0.5 * (hi + lo);  // 0 and half_fan exactly when neither side limits
  const double half = 0.5 * (hi - lo);
  std::vector<EndSpot> slots;
  const std::size_t n = std::max<std::size_t>(g.team_size, 1);
  for (std::size_t k = 0; k < n; ++k) {
    const double u =
        n == 1 ? 0.0 : -1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(n - 1);
    const double a = centre + u * half;
    slots.push_back({g.facing_rad + a, arc, Approach(a, arc, g.side_room, g.body_radius_m)});
  }
  return slots;
}

EndSpot ChooseEndSpot(const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                      const std::vector<Eigen::Vector2d>& teammates, const EndGeometry& g) {
  const double clearance = 2.0 * g.body_radius_m + kBodyGapM;
  std::vector<Eigen::Vector2d> parked;
  for (const Eigen::Vector2d& mate : teammates) {
    if ((mate - endpoint).norm() <= g.radius_m + kParkedMarginM) parked.push_back(mate);
  }
  const std::vector<EndSpot> slots = EndSlots(g);
  const EndSpot* best_clear = nullptr;
  double best_length = std::numeric_limits<double>::infinity();
  const EndSpot* best_free = nullptr;
  double best_path_room = -1;
  const EndSpot* roomiest = &slots.front();
  double roomiest_room = -1;
  for (const EndSpot& slot : slots) {
    const Eigen::Vector2d at = slot.At(endpoint);
    const Eigen::Vector2d staging = slot.StagingAt(endpoint);
    const double room = Room(at, parked);
    if (room > roomiest_room) {
      roomiest = &slot;
      roomiest_room = room;
    }
    if (room < clearance) continue;
    const double path_room = PathRoom(self, staging, at, parked);
    const double length = (staging - self).norm() + (at - staging).norm();
    if (path_room >= clearance && length < best_length) {
      best_clear = &slot;
      best_length = length;
    }
    if (path_room > best_path_room) {
      best_free = &slot;
      best_path_room = path_room;
    }
  }
  if (best_clear) return *best_clear;
  if (best_free) return *best_free;
  return *roomiest;
}

double FacingFromTeam(const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                      const std::vector<Eigen::Vector2d>& teammates) {
  Eigen::Vector2d team = self;
  for (const Eigen::Vector2d& mate : teammates) team += mate;
  const Eigen::Vector2d back = team / static_cast<double>(teammates.size() + 1) - endpoint;
  return back.norm() > 1e-6 ? std::atan2(back.y(), back.x()) : 0.0;
}

void SideRoom::Validate(std::string_view owner) const {
  for (const auto& [side, value] : {std::pair{".ccw_m", ccw_m}, std::pair{".cw_m", cw_m}}) {
    if (value == std::numeric_limits<double>::infinity()) continue;
    util::RequireInRange(std::string(owner) + side, value, util::Range::Closed(0.0, 1000.0));
  }
}

}  // namespace overwatch::behavior
