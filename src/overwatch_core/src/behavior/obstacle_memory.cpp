#include "overwatch/core/behavior/obstacle_memory.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kStepS = 0.1;          // the predicted arc is checked every this much
constexpr double kApproachEpsM = 1e-3;  // closer than the start by this much is approaching
constexpr double kNearM = 2.5;
constexpr double kLatencyS = 0.15;      // a behavior tick (0.05 s) and a sonar cycle (0.1 s)
constexpr double kStopStepM = 0.02;
// An echo is remembered at these fractions of the cone's half-width either side of the axis
// as well as on it (the hit may be anywhere in the cone; beams seeing through clear the rest).
constexpr std::array<double, 3> kArcFractions{-0.6, 0.0, 0.6};
// A later reading reaching beyond a point clears it only when the point is within this fraction
// of the half-width of the beam's axis. It is less than the off-axis points' fraction, so that a
// beam never clears the points its own echo placed off its axis: a thin wall end at the edge of
// the cone, which slips out of it as the robot moves, is still remembered (issue 11: the robot
// drove into such an end 1 s after its beam lost it).
constexpr double kClearFraction = 0.5;
static_assert(kClearFraction < kArcFractions[2], "a beam would clear its own off-axis points");
constexpr std::array<double, 6> kScales{1.0, 0.7, 0.45, 0.25, 0.1, 0.0};
// Below this share of the asked speed, a turn away is tried (sliding past a wall end).
constexpr double kSlideBelowScale = 0.45;
constexpr std::array<double, 3> kSlideTurnsRadps{0.3, 0.6, 0.9};

bool IsEcho(double range_m, const robot::SonarLayout& layout) {
  return std::isfinite(range_m) && range_m >= layout.min_range_m && range_m < layout.max_range_m;
}

Eigen::Vector2d ToOdom(const Pose2D& pose, double x, double y) {
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  return {pose.x_m + c * x - s * y, pose.y_m + s * x + c * y};
}

}  // namespace

void ObstacleMemory::Update(const robot::SonarRing& ring, const Pose2D& pose, double odometer_m,
                            std::int64_t now_ns) {
  Forget(odometer_m, now_ns);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!IsEcho(ring[i], layout_)) continue;
    const robot::SonarMount& m = layout_.mounts[i];
    const Eigen::Vector2d origin = ToOdom(pose, m.x_m, m.y_m);
    const double axis = pose.yaw_rad + m.yaw_rad;
    ClearThrough(origin, axis, ring[i]);
    if (ring[i] > kMaxRangeM) continue;
    const std::size_t older = points_.size();  // this echo's points refresh only older ones
    for (const double f : kArcFractions) {
      const double a = axis + f * 0.5 * layout_.beam_width_rad;
      Remember(origin + ring[i] * Eigen::Vector2d(std::cos(a), std::sin(a)), older, odometer_m,
               now_ns);
    }
  }
}

void ObstacleMemory::Forget(double odometer_m, std::int64_t now_ns) {
  const auto keep_ns = static_cast<std::int64_t>(kKeepS * 1e9);
  points_.erase(std::remove_if(points_.begin(), points_.end(),
                               [&](const Point& p) {
                                 return now_ns - p.seen_ns > keep_ns ||
                                        odometer_m - p.seen_odometer_m > kKeepTravelM;
                               }),
                points_.end());
}

void ObstacleMemory::ClearThrough(const Eigen::Vector2d& origin, double axis_rad,
                                  double range_m) {
  // Inside the inner part of the cone only (kClearFraction).
  const double half = kClearFraction * 0.5 * layout_.beam_width_rad;
  points_.erase(std::remove_if(points_.begin(), points_.end(),
                               [&](const Point& p) {
                                 const Eigen::Vector2d d = p.at - origin;
                                 const double r = d.norm();
                                 if (r < layout_.min_range_m || r > range_m - kClearBeyondM) {
                                   return false;
                                 }
                                 const double off = vision::AngleDifference(
                                     std::atan2(d.y(), d.x()), axis_rad);
                                 return std::abs(off) <= half;
                               }),
                points_.end());
}

void ObstacleMemory::Remember(const Eigen::Vector2d& at, std::size_t older, double odometer_m,
                              std::int64_t now_ns) {
  for (std::size_t k = 0; k < older; ++k) {
    if ((points_[k].at - at).norm() < kMergeM) {
      points_[k] = {at, now_ns, odometer_m};
      return;
    }
  }
  points_.push_back({at, now_ns, odometer_m});
}

namespace {

// True when driving (v, w) from pose for the horizon keeps the circle out of the margin of
// every point it approaches.
bool ArcIsSafe(double v, double w, const Pose2D& pose, const std::vector<const Eigen::Vector2d*>& near,
               const SafetyLimits& limits) {
  // First what the robot still travels straight on at its present speed before a new command
  // takes effect (a tick and a sonar cycle late) and while it decelerates; then the arc (v, w).
  const double now = limits.speed_now_mps;
  const double stop_m =
      std::copysign(std::abs(now) * kLatencyS + now * now / (2.0 * limits.accel_mps2), now);
  const int stop_steps = static_cast<int>(std::ceil(std::abs(stop_m) / kStopStepM));
  const int steps = static_cast<int>(std::ceil(kSafetyHorizonS / kStepS));
  for (const Eigen::Vector2d* q : near) {
    const double start = (*q - pose.position()).norm() - limits.radius_m;
    const auto unsafe = [&](const Pose2D& p) {
      const double gap = (*q - p.position()).norm() - limits.radius_m;
      return gap < limits.margin_m && gap < start - kApproachEpsM;
    };
    Pose2D p = pose;
    for (int k = 0; k < stop_steps; ++k) {
      p.x_m += stop_m / stop_steps * std::cos(p.yaw_rad);
      p.y_m += stop_m / stop_steps * std::sin(p.yaw_rad);
      if (unsafe(p)) return false;
    }
    for (int k = 0; k < steps; ++k) {
      const double yaw_mid = p.yaw_rad + 0.5 * w * kStepS;
      p.x_m += v * kStepS * std::cos(yaw_mid);
      p.y_m += v * kStepS * std::sin(yaw_mid);
      p.yaw_rad += w * kStepS;
      if (unsafe(p)) return false;
    }
  }
  return true;
}

}  // namespace

Twist2D LimitBySafety(const Twist2D& cmd, const Pose2D& pose, const ObstacleMemory& memory,
                      const SafetyLimits& limits) {
  if (cmd.linear_mps == 0) return cmd;
  std::vector<const Eigen::Vector2d*> near;
  for (const ObstacleMemory::Point& p : memory.points()) {
    if ((p.at - pose.position()).norm() < kNearM) near.push_back(&p.at);
  }
  // The largest allowed share of the forward speed along the arc of turn rate w.
  const auto allowed = [&](double w) {
    for (const double scale : kScales) {
      if (scale == 0.0 || ArcIsSafe(scale * cmd.linear_mps, w, pose, near, limits)) return scale;
    }
    return 0.0;
  };
  const double as_asked = allowed(cmd.angular_radps);
  if (as_asked >= kSlideBelowScale) return {as_asked * cmd.linear_mps, cmd.angular_radps};
  // Held back: the nearest turn rate (either way) that lets it go on at kSlideBelowScale or
  // more slides it along what holds it; with none, the command as asked, slowed.
  for (const double dw : kSlideTurnsRadps) {
    for (const double sign : {1.0, -1.0}) {
      const double w = std::clamp(cmd.angular_radps + sign * dw, -limits.max_turn_radps,
                                  limits.max_turn_radps);
      const double scale = allowed(w);
      if (scale >= kSlideBelowScale) return {scale * cmd.linear_mps, w};
    }
  }
  return {as_asked * cmd.linear_mps, cmd.angular_radps};
}

}  // namespace overwatch::behavior
