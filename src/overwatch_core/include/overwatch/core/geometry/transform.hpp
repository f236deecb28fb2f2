#pragma once
// Planar frame arithmetic on Pose2D (REP-103: metres, radians CCW). Free functions, no state.
#include <Eigen/Core>

#include "overwatch/robot/pose.hpp"

namespace overwatch::geometry {

// Wraps to (-pi, pi].
double WrapAngle(double rad);

// A point given in the frame of pose (for a robot pose: body frame, x forward, y left) expressed
// in the frame pose is given in (the world).
Eigen::Vector2d TransformPoint(const Pose2D& pose, const Eigen::Vector2d& local_m);

// The world pose of a frame mounted at `mount` (given in pose's frame), e.g. a sensor on a robot.
// The result's yaw is wrapped.
Pose2D Compose(const Pose2D& pose, const Pose2D& mount);

// True when x, y and yaw are all finite.
bool IsFinite(const Pose2D& pose);

}  // namespace overwatch::geometry
