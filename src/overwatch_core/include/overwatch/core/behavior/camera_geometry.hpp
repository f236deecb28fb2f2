#pragma once
// Pinhole geometry of the level pan cameras, for turning image columns and rows into bearings and
// floor distances. Camera frame: x along the optical axis, y to the left (REP-103); an image
// column right of centre has a negative angle (see vision/bearing.hpp).
#include <Eigen/Core>
#include <optional>

#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/robot/pose.hpp"

namespace overwatch::behavior {

// Where a camera was, in the frame of the robot pose given (odometry frame in practice).
struct CameraPose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw_rad = 0;  // optical axis
};

// camera: 0 left (+y mount), 1 right. pan_rad relative to the body, + = left.
CameraPose CameraPoseAt(const Pose2D& robot, int camera, double pan_rad,
                        const robot::CameraConfig& calibration);

// Focal length in pixels for an image width_px wide.
double FocalPx(int width_px, double hfov_rad);

// Camera-frame angle of the centre of column x_px (+ = left).
double ColumnAngle(double x_px, int width_px, double hfov_rad);

// Perpendicular depth (along the optical axis) of the floor seen at the lower edge of image row
// `row_px`, i.e. where a wall standing on the floor ends when row_px is its lowest pixel.
// Empty when that edge is at or above the horizon.
std::optional<double> FloorDepthBelowRow(int row_px, int height_px, double focal_px,
                                         double camera_height_m);

// The point at perpendicular depth depth_m on the ray of camera angle angle_rad.
Eigen::Vector2d PointOnRay(const CameraPose& camera, double depth_m, double angle_rad);

}  // namespace overwatch::behavior
