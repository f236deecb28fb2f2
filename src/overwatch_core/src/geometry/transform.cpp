#include "overwatch/core/geometry/transform.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace overwatch::geometry {

double WrapAngle(double rad) {
  const double wrapped = std::remainder(rad, 2 * M_PI);  // [-pi, pi]
  return wrapped <= -M_PI ? wrapped + 2 * M_PI : wrapped;
}

Eigen::Vector2d TransformPoint(const Pose2D& pose, const Eigen::Vector2d& local_m) {
  return pose.position() + Eigen::Rotation2Dd(pose.yaw_rad) * local_m;
}

Pose2D Compose(const Pose2D& pose, const Pose2D& mount) {
  const Eigen::Vector2d p = TransformPoint(pose, mount.position());
  return Pose2D{p.x(), p.y(), WrapAngle(pose.yaw_rad + mount.yaw_rad)};
}

bool IsFinite(const Pose2D& pose) {
  return std::isfinite(pose.x_m) && std::isfinite(pose.y_m) && std::isfinite(pose.yaw_rad);
}

}  // namespace overwatch::geometry
