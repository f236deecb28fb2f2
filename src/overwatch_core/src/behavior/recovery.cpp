#include "overwatch/core/behavior/recovery.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kRearHalfRad = 0.7;  // rear sector: beams within 40 degrees of backward
constexpr double kPi = 3.14159265358979323846;

double RearClearance(const SonarView& sonar) {
  return std::min(sonar.MinInSector(kPi - kRearHalfRad, kPi), sonar.MinInSector(-kPi, -kPi + kRearHalfRad));
}

// The nearest echo in the corridor the body sweeps backing straight: each rear-half echo placed
// on its beam axis (body frame), how far behind the body's back it lies when it is within the
// body's half-width (plus a margin) of the centre line; +infinity when none is. Sees what the
// rear sector misses: a wall end beside the back corner.
double FreeBehind(const SonarView& sonar, double body_radius_m) {
  constexpr double kMarginM = 0.05;
  double free = std::numeric_limits<double>::infinity();
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarMount& m = sonar.layout().mounts[static_cast<std::size_t>(i)];
    const double d = sonar.reading(i);
    if (!std::isfinite(d) || std::abs(m.yaw_rad) <= 0.5 * kPi) continue;
    const double x = m.x_m + d * std::cos(m.yaw_rad);
    const double y = m.y_m + d * std::sin(m.yaw_rad);
    if (x < 0 && std::abs(y) < body_radius_m + kMarginM) free = std::min(free, -x - body_radius_m);
  }
  return free;
}

}  // namespace

void StuckMonitor::Reset(const WorldModel& world) {
  anchor_ = world.pose().position();
  anchor_ns_ = world.now_ns();
}

bool StuckMonitor::Update(const WorldModel& world) {
  if ((world.pose().position() - anchor_).norm() > kProgressM) {
    Reset(world);
    return false;
  }
  return ElapsedS(anchor_ns_, world.now_ns()) >= kWindowS;
}

void BackOff::Start(const WorldModel& world, double corridor_m) {
  from_ = world.pose().position();
  start_ns_ = world.now_ns();
  turning_ = false;
  // Away from the echo that blocks the way ahead; with none, toward the freer side.
  const PathBlock block = world.sonar().FreeAhead(corridor_m);
  const sonar::SideDistances& sides = world.sonar().check().nearest;
  if (std::isfinite(block.free_m) && std::abs(block.lateral_m) > 0.05) {
    turn_sign_ = block.lateral_m > 0 ? -1.0 : 1.0;
  } else {
    turn_sign_ = sides.left_m >= sides.right_m ? 1.0 : -1.0;
  }
}

RoutineStep BackOff::Step(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  const bool timed_out = ElapsedS(start_ns_, world.now_ns()) > kTimeoutS;
  if (!turning_) {
    const bool far_enough = (world.pose().position() - from_).norm() >= kReverseM;
    const bool rear_clear = RearClearance(world.sonar()) > kRearClearanceM &&
                            FreeBehind(world.sonar(), ctx.options.robot.base.radius_m) >
                                kRearClearanceM;
    if (!far_enough && !timed_out && rear_clear) {
      Twist2D cmd;
      cmd.linear_mps = -kReverseMps;
      return {cmd, RoutineStatus::kRunning};
    }
    turning_ = true;
    turn_.StartHeading(vision::WrapAngle(world.pose().yaw_rad + turn_sign_ * kTurnRad), world.now_ns());
  }
  const RoutineStep turn = turn_.Step(ctx);
  if (turn.status != RoutineStatus::kRunning || timed_out) return {{}, RoutineStatus::kDone};
  return turn;
}

}  // namespace overwatch::behavior
