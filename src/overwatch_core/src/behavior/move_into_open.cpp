#include "overwatch/core/behavior/move_into_open.hpp"

#include <algorithm>
#include <cmath>

namespace overwatch::behavior {
namespace {

constexpr double kAheadHalfRad = 0.6;     // the sector that must be free to drive forward
constexpr double kAheadMarginM = 0.3;     // beyond the clearance
constexpr double kTurnAlignedRad = 0.35;  // best direction this close to forward: drive
constexpr double kSpeedFactor = 0.7;      // of cruise: this is positioning, not the bound

}  // namespace

void MoveIntoOpen::Start(const WorldModel& world) {
  phase_ = Phase::kDrive;
  start_position_ = world.pose().position();
  start_ns_ = world.now_ns();
}

bool MoveIntoOpen::WayAheadFree(const DriveContext& ctx) const {
  return ctx.world.sonar().MinInSector(-kAheadHalfRad, kAheadHalfRad) >
         ctx.options.open_clearance_m + kAheadMarginM;
}

RoutineStep MoveIntoOpen::Step(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  if (world.sonar().nearest_m() >= ctx.options.open_clearance_m) {
    return {{}, RoutineStatus::kDone};
  }
  const double travelled = (world.pose().position() - start_position_).norm();
  if (travelled > kMaxTravelM ||
      ElapsedS(start_ns_, world.now_ns()) > ctx.options.routine_timeout_s) {
    return {{}, RoutineStatus::kFailed};
  }
  const double best = world.sonar().check().best_direction_rad;
  const bool aligned = std::abs(best) < kTurnAlignedRad;
  if (phase_ == Phase::kDrive && !WayAheadFree(ctx) && !aligned) phase_ = Phase::kTurn;
  if (phase_ == Phase::kTurn && aligned) phase_ = Phase::kDrive;
  if (phase_ == Phase::kTurn) {
    Twist2D cmd;
    cmd.angular_radps = TurnRateFor(best, ctx);
    return {cmd, RoutineStatus::kRunning};
  }
  const double speed =
      std::min(kSpeedFactor * ctx.cruise_mps,
               SpeedForClearance(world.sonar().ahead_m(), ctx.options.safe_distance_m, ctx));
  if (speed <= 0) return {{}, RoutineStatus::kFailed};  // boxed in
  // Mostly straight on (past the wall's end), edging gently away from the obstacles.
  const double steer = std::clamp(0.15 * best, -0.2, 0.2);
  return {SteerToward(steer, speed, ctx), RoutineStatus::kRunning};
}

}  // namespace overwatch::behavior
