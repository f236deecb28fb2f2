#pragma once
// Planar pose and velocity: the vocabulary of every package (robot interface, behavior,
// simulator, conversions), hence in namespace overwatch itself.
// World frame: x right (east), y up (north), yaw CCW from +x, metres and radians (REP-103).
#include <Eigen/Core>

namespace overwatch {

struct Pose2D {
  double x_m = 0;
  double y_m = 0;
  double yaw_rad = 0;
  Eigen::Vector2d position() const { return {x_m, y_m}; }
};

// Body-frame velocity command or measurement: forward speed and yaw rate.
struct Twist2D {
  double linear_mps = 0;
  double angular_radps = 0;
};

// Odometry as a base reports it: integrated pose (drifts) and measured body velocity.
struct Odometry2D {
  Pose2D pose;
  Twist2D velocity;
};

}  // namespace overwatch
