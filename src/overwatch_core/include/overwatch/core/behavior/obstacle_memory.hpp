#pragma once
// The behavior's short-term local obstacle memory and the safety layer on top of it (issue 11,
// "snagging on wall ends"). The sonar ring sees a wall end only while it is in a cone: the side
// beams of a 0.8 m body leave gaps between them at close range, nothing under the minimum range
// has a true distance, and a wall end the robot drives past leaves the front cones long before
// it is beside the collision circle. So every echo is remembered where it was seen, in the
// odometry frame (locally consistent), for a few seconds and a few metres of travel, and every
// motion command is checked against what is remembered before it goes out.
//
// Contracts:
// - An echo is placed at the echo's range on its beam's axis and 0.6 of the half-cone either
//   side of it (the sonar reports the nearest hit anywhere in the cone; echoes are kept only out
//   to kMaxRangeM). The points that were not the hit are cleared by later beams (below).
// - A remembered point is forgotten after kKeepS (also in the ring's blind spots, such as beside
//   a front corner, where it can be neither refreshed nor seen through: keeping those longer was
//   tried and cost more than it saved, docs/behavior.md), after the robot has driven
//   kKeepTravelM since it was seen (odometry drift), or as soon as a later echo of a beam whose
//   inner cone (half of the half-width either side of the axis) contains it reaches well beyond
//   it (the beam sees through where the point was: it was elsewhere in the old cone, or it was
//   an intruder that walked on). A beam's own off-axis points lie outside its inner cone: the
//   object may have been at the cone's edge and slipped out of it, which a later reading cannot
//   tell apart.
// - Only sensors: no arena truth.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/robot/sensors.hpp"

namespace overwatch::behavior {

class ObstacleMemory {
 public:
  static constexpr double kKeepS = 10.0;
  static constexpr double kKeepTravelM = 3.0;
  static constexpr double kMaxRangeM = 1.4;    // echoes farther than this are not remembered
  static constexpr double kMergeM = 0.04;      // a new echo this close to a kept one refreshes it
  static constexpr double kClearBeyondM = 0.15;  // a beam reaching this far past a point clears it

  explicit ObstacleMemory(const robot::SonarLayout& layout) : layout_(layout) {}

  // One sonar ring (raw: +infinity or a value outside the sensor's range is no echo) taken at
  // odometry pose `pose`; odometer_m is the distance driven so far (monotonic).
  void Update(const robot::SonarRing& ring, const Pose2D& pose, double odometer_m,
              std::int64_t now_ns);

  struct Point {
    Eigen::Vector2d at;  // odometry frame
    std::int64_t seen_ns;
    double seen_odometer_m;
  };
  const std::vector<Point>& points() const { return points_; }

 private:
  void Forget(double odometer_m, std::int64_t now_ns);
  void ClearThrough(const Eigen::Vector2d& origin, double axis_rad, double range_m);
  // A new point, or a refresh of one of points_[0, older) within kMergeM of it. The points of
  // one echo never merge with each other: close in (under 0.3 m) its three would collapse into
  // the last, on one side of the cone.
  void Remember(const Eigen::Vector2d& at, std::size_t older, double odometer_m,
                std::int64_t now_ns);

  robot::SonarLayout layout_;
  std::vector<Point> points_;
};

// The safety layer: the largest part of cmd's forward (or backward) speed with which the body
// circle of radius_m, following the arc (v, w) for kSafetyHorizonS, never comes within margin_m
// of a remembered point that it is approaching. A point already within the margin does not stop
// a motion that takes the body away from it (so the robot can always leave). When that is less
// than half the asked speed, the turn rate nearest to the asked one (0.3, 0.6, 0.9 rad/s either
// way, within max_turn_radps) that allows at least that much is taken instead: the robot slides
// along the wall end that holds it rather than stopping in front of it (the routine steers back
// to its goal on the next tick).
// Turning in place passes unchanged: it does not move the circle (the collision model of the
// robot config). pose: odometry pose now.
struct SafetyLimits {
  double radius_m = 0.4;
  double margin_m = 0.06;
  double max_turn_radps = 1.2;
  double speed_now_mps = 0;  // the measured forward speed (odometry): its stopping distance counts
  double accel_mps2 = 1.0;   // the base's deceleration limit
};
inline constexpr double kSafetyHorizonS = 0.8;
Twist2D LimitBySafety(const Twist2D& cmd, const Pose2D& pose, const ObstacleMemory& memory,
                      const SafetyLimits& limits);

}  // namespace overwatch::behavior
