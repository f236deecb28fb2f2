#include "overwatch/core/behavior/move_to_waypoint.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kSidestepClearM = 1.0;      // turn until this much is free ahead...
constexpr double kSidestepMaxTurnRad = 1.6;  // ...or this far
constexpr double kSidestepDriveM = 0.8;      // drive on at least this far...
constexpr double kSidestepMaxDriveM = 3.0;   // ...and on while the way to the aim is blocked
constexpr double kAimSectorHalfRad = 0.7;
constexpr double kCornerClearM = 0.7;  // beams within 35 degrees of ahead
constexpr double kFlankClearM = 0.4;   // beams within 63 degrees of ahead
constexpr double kStopMarginM = 0.3;   // stopped by sonar this far inside the radius: END
constexpr double kStagedM = 0.4;       // an END spot's staging point is reached this close...
constexpr double kOnRayRad = 0.35;     // ...or once within 20 degrees of the spot's ray
constexpr double kDetourLookaheadM = 1.0;  // steer around remembered obstacles this far ahead

}  // namespace

std::string_view to_string(WayPointSide s) { return s == WayPointSide::kLeft ? "LEFT" : "RIGHT"; }

void MoveToWaypoint::Start(WayPointSide side, const WorldModel& world,
                           std::optional<EndSpot> spot) {
  side_ = side;
  spot_ = spot;
  staged_ = false;
  // The spot's direction is kept absolute: odometry's heading drifts while the robot drives in
  // (tens of degrees over a long approach), the compass does not.
  spot_compass_rad_.reset();
  if (spot && world.has_compass()) spot_compass_rad_ = world.ToAbsolute(spot->angle_rad);
  phase_ = Phase::kSeek;
  sidesteps_ = 0;
  detour_sign_ = 1;
  start_ns_ = world.now_ns();
  const double range = world.EndpointRange().value_or(10.0);
  timeout_s_ = 60.0 + 4.0 * range / 0.3;
}

Eigen::Vector2d MoveToWaypoint::AimPoint(const DriveContext& ctx,
                                         const Eigen::Vector2d& endpoint) const {
  if (spot_) return staged_ ? spot_->At(endpoint) : spot_->StagingAt(endpoint);
  const Eigen::Vector2d toward = (endpoint - ctx.world.pose().position()).normalized();
  // Beacon kept on the left: pass it on its right-hand side, seen from the robot.
  const Eigen::Vector2d right(toward.y(), -toward.x());
  const double sign = side_ == WayPointSide::kLeft ? 1.0 : -1.0;
  return endpoint + sign * std::min(ctx.options.end_lateral_m, ctx.options.EndRange()) * right;
}

RoutineStep MoveToWaypoint::Step(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  if (ElapsedS(start_ns_, world.now_ns()) > timeout_s_) return {{}, RoutineStatus::kFailed};
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (!endpoint) return {{}, RoutineStatus::kFailed};
  if (spot_ && spot_compass_rad_) spot_->angle_rad = world.ToOdom(*spot_compass_rad_);
  if (phase_ != Phase::kSeek) return Sidestep(ctx);
  return Seek(ctx, *endpoint);
}

RoutineStep MoveToWaypoint::Seek(const DriveContext& ctx, const Eigen::Vector2d& endpoint) {
  const WorldModel& world = ctx.world;
  const double range = world.DistanceTo(endpoint);
  // To go: to the team's END spot, or to the pair's end range.
  const double to_go = spot_ ? world.DistanceTo(spot_->At(endpoint)) - kSpotReachedM
                             : range - ctx.options.EndRange();
  if (to_go <= 0) return {{}, RoutineStatus::kDone};
  if (spot_ && !staged_) staged_ = Staged(world, endpoint);
  const double ahead = world.sonar().ahead_m();
  if (ahead <= ctx.options.safe_distance_m) {
    if (range <= ctx.options.endpoint_radius_m - kStopMarginM) return {{}, RoutineStatus::kDone};
    if (++sidesteps_ > kMaxSidesteps) return {{}, RoutineStatus::kFailed};
    const double left = world.sonar().MinInSector(0.2, 1.3);
    const double right = world.sonar().MinInSector(-1.3, -0.2);
    sidestep_turn_sign_ = left >= right ? 1.0 : -1.0;
    sidestep_start_yaw_ = world.pose().yaw_rad;
    phase_ = Phase::kSidestepTurn;
    return {{}, RoutineStatus::kRunning};
  }
  const Eigen::Vector2d aim = AimPoint(ctx, endpoint);
  const double speed =
      std::min({ctx.cruise_mps, SpeedForClearance(ahead, ctx.options.safe_distance_m, ctx),
                ctx.options.approach_gain_per_s * to_go + 0.05});
  // Around what the obstacle memory shows between here and the aim point, keeping to the side
  // taken last time (a detour that flips sides every tick goes nowhere). Not in the end zone:
  // there the wall ahead may be the beacon's, where stopping on the sonar is arriving. Not on a
  // team's way to its END spot: the spot was chosen for a clear way past the parked teammates,
  // and detours around them circled in the pocket between them and an obstacle in front of the
  // staging point (medium_4242_008_n5 seed 1: 630 s, until the mission's limit).
  double heading = world.BearingBody(aim);
  const double lookahead = std::min(kDetourLookaheadM, world.DistanceTo(aim));
  const bool end_zone = range <= ctx.options.endpoint_radius_m + kDetourLookaheadM;
  if (const std::optional<double> free = end_zone || spot_ ? std::nullopt
                                         : FreeHeading(ctx, heading, lookahead, detour_sign_)) {
    if (*free != heading) detour_sign_ = *free > heading ? 1.0 : -1.0;
    heading = *free;
  }
  return {SteerToward(heading, speed, ctx), RoutineStatus::kRunning};
}

bool MoveToWaypoint::Staged(const WorldModel& world, const Eigen::Vector2d& endpoint) const {
  const Eigen::Vector2d self = world.pose().position();
  if ((self - spot_->StagingAt(endpoint)).norm() <= kStagedM) return true;
  // Already on the last leg: between the staging point and the spot, near the spot's ray.
  const Eigen::Vector2d from_spot = self - spot_->At(endpoint);
  const Eigen::Vector2d ray(std::cos(spot_->angle_rad), std::sin(spot_->angle_rad));
  const double along = from_spot.dot(ray);
  const double across = std::abs(from_spot.x() * ray.y() - from_spot.y() * ray.x());
  return along <= spot_->approach_m + kStagedM &&
         std::atan2(across, std::max(along, 1e-6)) <= kOnRayRad;
}

bool MoveToWaypoint::FrontClear(const WorldModel& world) {
  // The body is 0.8 m across its collision circle: straight ahead is not enough, the front
  // corners' beams must be clear too.
  return world.sonar().ahead_m() >= kSidestepClearM &&
         world.sonar().MinInSector(-0.6, 0.6) >= kCornerClearM &&
         world.sonar().MinInSector(-1.1, 1.1) >= kFlankClearM;
}

bool MoveToWaypoint::AimBlocked(const DriveContext& ctx) const {
  const std::optional<Eigen::Vector2d> endpoint = ctx.world.endpoint();
  if (!endpoint) return false;
  const double bearing = ctx.world.BearingBody(AimPoint(ctx, *endpoint));
  return ctx.world.sonar().MinInSector(bearing - kAimSectorHalfRad, bearing + kAimSectorHalfRad) <
         kSidestepClearM;
}

RoutineStep MoveToWaypoint::Sidestep(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  if (phase_ == Phase::kSidestepTurn) {
    const double turned =
        std::abs(vision::AngleDifference(world.pose().yaw_rad, sidestep_start_yaw_));
    if (!FrontClear(world) && turned < kSidestepMaxTurnRad) {
      Twist2D cmd;
      cmd.angular_radps = sidestep_turn_sign_ * ctx.turn_radps * 0.6;
      return {cmd, RoutineStatus::kRunning};
    }
    phase_ = Phase::kSidestepDrive;
    sidestep_start_ = world.pose().position();
  }
  const double ahead = world.sonar().ahead_m();
  const double driven = (world.pose().position() - sidestep_start_).norm();
  const bool done = (driven >= kSidestepDriveM && !AimBlocked(ctx)) ||
                    driven >= kSidestepMaxDriveM || ahead <= ctx.options.safe_distance_m;
  if (done) {
    phase_ = Phase::kSeek;
    return {{}, RoutineStatus::kRunning};
  }
  const double speed = SpeedForClearance(ahead, ctx.options.safe_distance_m, ctx);
  return {SteerToward(0.0, speed, ctx), RoutineStatus::kRunning};
}

}  // namespace overwatch::behavior
