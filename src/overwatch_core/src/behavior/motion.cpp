#include "overwatch/core/behavior/motion.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace overwatch::behavior {
namespace {

constexpr double kTurnGain = 1.8;  // 1/s
constexpr double kMinTurnRadps = 0.12;
constexpr double kSideRepulsion = 6.0;    // rad/s per metre of missing side clearance
constexpr double kPathMarginM = 0.1;    // the swept corridor: collision radius + this
constexpr double kPathStopM = 0.15;     // stop this short of an echo (sonar min range: 0.15 m)
constexpr double kFreeHeadingStepRad = 0.2618;  // 15 degrees
constexpr int kFreeHeadingSteps = 6;               // up to 90 degrees either way
constexpr double kStillLinearMps = 0.02;
constexpr double kStillAngularRadps = 0.03;

}  // namespace

std::string_view to_string(RoutineStatus s) {
  switch (s) {
    case RoutineStatus::kRunning:
      return "RUNNING";
    case RoutineStatus::kDone:
      return "DONE";
    case RoutineStatus::kFailed:
      return "FAILED";
  }
  return "UNKNOWN";
}

double TurnRateFor(double error_rad, const DriveContext& ctx) {
  if (error_rad == 0) return 0;
  const double rate = std::clamp(kTurnGain * error_rad, -ctx.turn_radps, ctx.turn_radps);
  return std::abs(rate) < kMinTurnRadps ? std::copysign(kMinTurnRadps, error_rad) : rate;
}

double SpeedForClearance(double free_m, double stop_m, const DriveContext& ctx) {
  if (!(free_m > stop_m)) return 0;
  return std::min(ctx.cruise_mps, ctx.options.approach_gain_per_s * (free_m - stop_m) + 0.03);
}

Twist2D SteerToward(double bearing_rad, double speed_mps, const DriveContext& ctx) {
  Twist2D cmd;
  const double misalignment = std::abs(bearing_rad);
  // Driving: proportional, no floor (a floor would make the heading chatter); in place: floored.
  cmd.angular_radps = misalignment < kTurnInPlaceRad
                          ? std::clamp(kTurnGain * bearing_rad, -ctx.turn_radps, ctx.turn_radps)
                          : TurnRateFor(bearing_rad, ctx);
  if (misalignment < kTurnInPlaceRad) {
    const double c = std::cos(misalignment * 1.5);
    cmd.linear_mps = speed_mps * std::max(0.0, c);
  }
  const sonar::SideDistances& sides = ctx.world.sonar().check().nearest;
  const double min_side = ctx.options.min_side_clearance_m;
  const double push =
      std::max(0.0, min_side - sides.right_m) - std::max(0.0, min_side - sides.left_m);
  if (cmd.linear_mps > 0) {
    cmd.angular_radps =
        std::clamp(cmd.angular_radps + kSideRepulsion * push, -ctx.turn_radps, ctx.turn_radps);
    GuardPath(ctx, cmd);
  }
  return cmd;
}

double PathCorridorM(const BehaviorOptions& options) {
  return options.robot.base.radius_m + kPathMarginM;
}

void GuardPath(const DriveContext& ctx, Twist2D& cmd) {
  const PathBlock block = ctx.world.sonar().FreeAhead(PathCorridorM(ctx.options));
  if (!std::isfinite(block.free_m)) return;
  // Slowing only: a turn away from the echo was tried and made more contacts on the
  // development set (12 vs 4 in 30 runs), steering into the next wall in clutter.
  cmd.linear_mps = std::min(cmd.linear_mps, SpeedForClearance(block.free_m, kPathStopM, ctx));
}

Twist2D SafeCommand(const DriveContext& ctx, const Twist2D& cmd) {
  const BehaviorOptions& o = ctx.options;
  if (!(o.safety_margin_m > 0)) return cmd;
  return LimitBySafety(cmd, ctx.world.pose(), ctx.world.obstacles(),
                       {o.robot.base.radius_m, o.safety_margin_m, o.robot.base.max_yaw_rate_radps,
                        ctx.world.velocity().linear_mps, o.robot.base.max_linear_accel_mps2});
}

std::optional<double> FreeHeading(const DriveContext& ctx, double bearing_rad, double lookahead_m,
                                  double prefer_sign) {
  const double radius = PathCorridorM(ctx.options);
  const Pose2D& pose = ctx.world.pose();
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  std::vector<Eigen::Vector2d> body;  // the remembered points within reach, body frame
  for (const ObstacleMemory::Point& p : ctx.world.obstacles().points()) {
    const Eigen::Vector2d d = p.at - pose.position();
    if (d.norm() > lookahead_m + radius) continue;
    body.emplace_back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
  const auto free = [&](double heading) {
    const double hc = std::cos(heading);
    const double hs = std::sin(heading);
    for (const Eigen::Vector2d& p : body) {
      const double along = hc * p.x() + hs * p.y();
      const double across = -hs * p.x() + hc * p.y();
      if (along <= 0 || std::abs(across) >= radius) continue;
      if (along - std::sqrt(radius * radius - across * across) < lookahead_m) return false;
    }
    return true;
  };
  if (free(bearing_rad)) return bearing_rad;
  const double first = prefer_sign < 0 ? -1.0 : 1.0;
  for (int k = 1; k <= kFreeHeadingSteps; ++k) {
    for (const double sign : {first, -first}) {
      const double heading = bearing_rad + sign * k * kFreeHeadingStepRad;
      if (free(heading)) return heading;
    }
  }
  return std::nullopt;
}

bool IsStill(const WorldModel& world) {
  return std::abs(world.velocity().linear_mps) < kStillLinearMps &&
         std::abs(world.velocity().angular_radps) < kStillAngularRadps;
}

double ElapsedS(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-9;
}

}  // namespace overwatch::behavior
