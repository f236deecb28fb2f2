#include "overwatch/core/behavior/orient_vehicle.hpp"

#include <cmath>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {

void OrientVehicle::StartFacing(const Eigen::Vector2d& target, std::int64_t now_ns) {
  target_ = target;
  heading_rad_.reset();
  start_ns_ = now_ns;
}

void OrientVehicle::StartHeading(double heading_rad, std::int64_t now_ns) {
  target_.reset();
  heading_rad_ = heading_rad;
  start_ns_ = now_ns;
}

RoutineStep OrientVehicle::Step(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  if (ElapsedS(start_ns_, world.now_ns()) > ctx.options.routine_timeout_s) {
    return {{}, RoutineStatus::kFailed};
  }
  double error = 0;
  if (target_) {
    error = world.BearingBody(*target_);
  } else if (heading_rad_) {
    error = vision::AngleDifference(*heading_rad_, world.pose().yaw_rad);
  } else {
    return {{}, RoutineStatus::kFailed};
  }
  if (std::abs(error) < kToleranceRad) {
    return {{}, IsStill(world) ? RoutineStatus::kDone : RoutineStatus::kRunning};
  }
  Twist2D cmd;
  cmd.angular_radps = TurnRateFor(error, ctx);
  return {cmd, RoutineStatus::kRunning};
}

}  // namespace overwatch::behavior
