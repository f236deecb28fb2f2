#pragma once
// MoveToWaypoint (ARL-MR-589 3.3.3): drive to the endpoint and end the mission. Steers on the
// endpoint estimate (refreshed by every beacon sighting), slows on the sonar, and aims
// end_lateral_m beside the beacon on the chosen side (the seed's WayPointSide) so that the two
// robots park side by side, not one behind the other. Done (ReachedDestination) at end_range_m,
// or when the sonar stops it inside the endpoint radius. Blocked further out, it sidesteps:
// turns toward the freer front quarter and drives on until the way toward the aim point is
// clear, a few times at most. On the way to the endpoint (not to a team's END spot) it steers
// around what the obstacle memory shows within a metre toward the aim point (FreeHeading), on
// the side it took last, until the end zone.
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/core/behavior/motion.hpp"

namespace overwatch::behavior {

// Side of the endpoint to keep while approaching: kLeft keeps the beacon on the robot's left
// (so the robot parks to the right of it, seen from the approach).
enum class WayPointSide : std::uint8_t { kLeft, kRight };
std::string_view to_string(WayPointSide s);

class MoveToWaypoint {
 public:
  static constexpr int kMaxSidesteps = 6;

  // spot: a team's END spot (end_slots.hpp): aim at its staging point, then (staged: reached, or
  // already on the spot's ray inside it) at the spot itself instead of beside the beacon; done
  // within kSpotReachedM of it.
  void Start(WayPointSide side, const WorldModel& world, std::optional<EndSpot> spot = std::nullopt);
  static constexpr double kSpotReachedM = 0.2;
  RoutineStep Step(const DriveContext& ctx);
  int sidesteps() const { return sidesteps_; }

 private:
  enum class Phase : std::uint8_t { kSeek, kSidestepTurn, kSidestepDrive };
  RoutineStep Seek(const DriveContext& ctx, const Eigen::Vector2d& endpoint);
  RoutineStep Sidestep(const DriveContext& ctx);
  // The sonar sees something within a metre in the direction of the aim point.
  bool AimBlocked(const DriveContext& ctx) const;
  static bool FrontClear(const WorldModel& world);
  bool Staged(const WorldModel& world, const Eigen::Vector2d& endpoint) const;
  Eigen::Vector2d AimPoint(const DriveContext& ctx, const Eigen::Vector2d& endpoint) const;

  WayPointSide side_ = WayPointSide::kLeft;
  std::optional<EndSpot> spot_;
  std::optional<double> spot_compass_rad_;  // spot_'s direction from the beacon, absolute
  bool staged_ = false;  // the staging point of spot_ is behind: aim at the spot
  Phase phase_ = Phase::kSeek;
  int sidesteps_ = 0;
  double sidestep_turn_sign_ = 1;
  double detour_sign_ = 1;  // the side FreeHeading last steered to (+ = left)
  double sidestep_start_yaw_ = 0;
  Eigen::Vector2d sidestep_start_ = Eigen::Vector2d::Zero();
  std::int64_t start_ns_ = 0;
  double timeout_s_ = 0;
};

}  // namespace overwatch::behavior
