#include "overwatch/core/behavior/move_to_wall.hpp"

#include <algorithm>
#include <cmath>

namespace overwatch::behavior {
namespace {

constexpr double kWallMatchM = 0.8;       // wall line estimate vs echo: same wall if this close

// Body centre to the front sonars (0.40 m on the ATRV-Jr): the farthest forward front mount.
double FrontOverhangM(const robot::SonarLayout& layout) {
  double overhang = 0;
  for (const robot::SonarMount& m : layout.mounts) {
    if (m.side == robot::SonarSide::kFront) overhang = std::max(overhang, m.x_m);
  }
  return overhang;
}

double DistanceToLine(const Eigen::Vector2d& p, const WallSegment& wall) {
  const Eigen::Vector2d along = (wall.far - wall.near).normalized();
  const Eigen::Vector2d d = p - wall.near;
  return std::abs(along.x() * d.y() - along.y() * d.x());
}

}  // namespace

void MoveToWall::Start(const CoverGoal& goal, const WorldModel& world) {
  goal_ = goal;
  start_ns_ = world.now_ns();
  const double distance = world.DistanceTo(goal.goal);
  timeout_s_ = 30.0 + 4.0 * distance / 0.3;
}

bool MoveToWall::EchoIsWall(const WorldModel& world, double ahead_m) const {
  const double to_line = DistanceToLine(world.pose().position(), goal_.wall) -
                         FrontOverhangM(world.sonar().layout());
  return to_line <= ahead_m + kWallMatchM;
}

RoutineStep MoveToWall::Step(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  if (ElapsedS(start_ns_, world.now_ns()) > timeout_s_) return {{}, RoutineStatus::kFailed};
  const double distance = world.DistanceTo(goal_.goal);
  const double bearing = world.BearingBody(goal_.goal);
  const bool passed = distance < kPassedM && std::abs(bearing) > 1.5708;
  if (distance < kArrivedM || passed) return {{}, RoutineStatus::kDone};
  const double ahead = world.sonar().ahead_m();
  if (world.sonar().ahead_settled_m() <= ctx.options.wall_stop_m) {
    return {{}, EchoIsWall(world, ahead) ? RoutineStatus::kDone : RoutineStatus::kFailed};
  }
  const double speed =
      std::min({ctx.cruise_mps, SpeedForClearance(ahead, ctx.options.wall_stop_m, ctx),
                ctx.options.approach_gain_per_s * distance + 0.05});
  const Twist2D cmd = SteerToward(bearing, speed, ctx);
  // Within reach of the goal and held back by what the sonar or the obstacle memory shows: the
  // wall is nearer than its estimate put it, and the robot is as close to it as it can get
  // (squad seed 10 waited 0.121 m from its goal until StuckMonitor backed it out of cover).
  // Held: it would drive (the goal is not so far off that it turns in place) and GuardPath or
  // the safety layer stops it; the safety layer is asked only within reach.
  if (distance < kPassedM && std::abs(bearing) < kTurnInPlaceRad &&
      SafeCommand(ctx, cmd).linear_mps <= 0) {
    return {{}, RoutineStatus::kDone};
  }
  return {cmd, RoutineStatus::kRunning};
}

}  // namespace overwatch::behavior
