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

constexpr double kSightMarginM = 0.3;  // about half a beacon panel: a body this close to a
                                       // sight line hides the panel's range-giving edge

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

// self -> the slot's staging point -> the slot.
double ApproachLength(const Eigen::Vector2d& self, const EndSpot& slot,
                      const Eigen::Vector2d& endpoint) {
  const Eigen::Vector2d staging = slot.StagingAt(endpoint);
  return (staging - self).norm() + (slot.At(endpoint) - staging).norm();
}

// How many of the robots still coming would have a body parked at `at` on their line of sight
// to the beacon (within a body and kSightMarginM of it).
int HiddenSightLines(const Eigen::Vector2d& at, const Eigen::Vector2d& endpoint,
                     const std::vector<Eigen::Vector2d>& coming, double body_radius_m) {
  int hidden = 0;
  for (const Eigen::Vector2d& mate : coming) {
    if (DistanceToSegment(at, mate, endpoint) < body_radius_m + kSightMarginM) ++hidden;
  }
  return hidden;
}

// The least total approach length with which coming[from..] each take a different slot of
// `open` (indices into slots); robots beyond the slots' number add nothing. At most 4 robots
// and 5 slots: exhaustive.
double ShortestAssignment(const std::vector<Eigen::Vector2d>& coming, std::size_t from,
                          const std::vector<EndSpot>& slots, std::vector<std::size_t>& open,
                          const Eigen::Vector2d& endpoint) {
  if (from >= coming.size() || open.empty()) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < open.size(); ++k) {
    const std::size_t slot = open[k];
    open.erase(open.begin() + static_cast<std::ptrdiff_t>(k));
    best = std::min(best, ApproachLength(coming[from], slots[slot], endpoint) +
                              ShortestAssignment(coming, from + 1, slots, open, endpoint));
    open.insert(open.begin() + static_cast<std::ptrdiff_t>(k), slot);
  }
  return best;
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
  std::vector<Eigen::Vector2d> coming;
  for (const Eigen::Vector2d& mate : teammates) {
    const bool at_end = (mate - endpoint).norm() <= g.radius_m + kParkedMarginM;
    (at_end ? parked : coming).push_back(mate);
  }
  const std::vector<EndSpot> slots = EndSlots(g);
  std::vector<std::size_t> free;
  const EndSpot* roomiest = &slots.front();
  double roomiest_room = -1;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const double room = Room(slots[i].At(endpoint), parked);
    if (room > roomiest_room) {
      roomiest = &slots[i];
      roomiest_room = room;
    }
    if (room >= clearance) free.push_back(i);
  }
  // Lexicographic: a clear approach; then, of clear ones, the fewest sight lines hidden and the
  // shortest team total; of the others, the roomiest approach.
  struct Key {
    int blocked = 1;
    int hides = 0;
    double cost = std::numeric_limits<double>::infinity();
    bool operator<(const Key& o) const {
      if (blocked != o.blocked) return blocked < o.blocked;
      if (hides != o.hides) return hides < o.hides;
      return cost < o.cost;
    }
  };
  const EndSpot* best = nullptr;
  Key best_key;
  for (const std::size_t i : free) {
    const EndSpot& slot = slots[i];
    const Eigen::Vector2d at = slot.At(endpoint);
    const Eigen::Vector2d staging = slot.StagingAt(endpoint);
    const double path_room = PathRoom(self, staging, at, parked);
    Key key;
    if (path_room >= clearance) {
      key.blocked = 0;
      key.hides = HiddenSightLines(at, endpoint, coming, g.body_radius_m);
      std::vector<std::size_t> rest;
      for (const std::size_t j : free) {
        if (j != i) rest.push_back(j);
      }
      key.cost = ApproachLength(self, slot, endpoint) +
                 ShortestAssignment(coming, 0, slots, rest, endpoint);
    } else {
      key.cost = -path_room;
    }
    if (!best || key < best_key) {
      best = &slot;
      best_key = key;
    }
  }
  return best ? *best : *roomiest;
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
