#pragma once
// MoveIntoOpen (ARL-MR-589 3.3.5): get at least open_clearance_m (30 in) from every obstacle the
// sonar sees, to set up the next bound. While the way ahead is free the robot drives forward,
// edging away from a close side: after RotateIntoWall that carries it along the cover and past
// the wall's end nearer the endpoint. Otherwise it first turns toward CheckSonar's best
// direction. Facing the waypoint afterwards is OrientVehicle's job (BoundForward chains them).
#include <Eigen/Core>
#include <cstdint>

#include "overwatch/core/behavior/motion.hpp"

namespace overwatch::behavior {

class MoveIntoOpen {
 public:
  static constexpr double kMaxTravelM = 3.0;  // give up (kFailed) after driving this far

  void Start(const WorldModel& world);
  RoutineStep Step(const DriveContext& ctx);

 private:
  enum class Phase : std::uint8_t { kDrive, kTurn };
  bool WayAheadFree(const DriveContext& ctx) const;

  Phase phase_ = Phase::kDrive;
  Eigen::Vector2d start_position_ = Eigen::Vector2d::Zero();
  std::int64_t start_ns_ = 0;
};

}  // namespace overwatch::behavior
