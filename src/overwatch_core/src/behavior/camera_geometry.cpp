#include "overwatch/core/behavior/camera_geometry.hpp"

#include <cmath>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {

CameraPose CameraPoseAt(const Pose2D& robot, int camera, double pan_rad,
                        const robot::CameraConfig& calibration) {
  const double lateral = camera == 0 ? calibration.lateral_offset_m : -calibration.lateral_offset_m;
  const double c = std::cos(robot.yaw_rad);
  const double s = std::sin(robot.yaw_rad);
  CameraPose pose;
  pose.position = robot.position() + Eigen::Vector2d(c * calibration.mount_forward_m - s * lateral,
                                                     s * calibration.mount_forward_m + c * lateral);
  pose.yaw_rad = vision::WrapAngle(robot.yaw_rad + pan_rad);
  return pose;
}

double FocalPx(int width_px, double hfov_rad) { return 0.5 * width_px / std::tan(0.5 * hfov_rad); }

double ColumnAngle(double x_px, int width_px, double hfov_rad) {
  vision::CameraModel model;
  model.width_px = width_px;
  model.hfov_rad = hfov_rad;
  return vision::PixelToAngle(x_px, model);
}

std::optional<double> FloorDepthBelowRow(int row_px, int height_px, double focal_px,
                                         double camera_height_m) {
  const double below_horizon_px = (row_px + 1.0) - 0.5 * height_px;
  if (below_horizon_px <= 0.5) return std::nullopt;
  return camera_height_m * focal_px / below_horizon_px;
}

Eigen::Vector2d PointOnRay(const CameraPose& camera, double depth_m, double angle_rad) {
  const Eigen::Vector2d local(depth_m, depth_m * std::tan(angle_rad));
  const double c = std::cos(camera.yaw_rad);
  const double s = std::sin(camera.yaw_rad);
  return camera.position +
         Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

}  // namespace overwatch::behavior
