#pragma once
// OrientVehicle (ARL-MR-589 3.3.1): turn in place until the robot faces a target, here the
// endpoint estimate (or any odometry-frame heading) rather than a pixel, so it works while the
// beacon is briefly occluded. Done when within tolerance and no longer turning.
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "overwatch/core/behavior/motion.hpp"

namespace overwatch::behavior {

class OrientVehicle {
 public:
  static constexpr double kToleranceRad = 0.05;  // about 3 degrees

  // Face an odometry-frame point.
  void StartFacing(const Eigen::Vector2d& target, std::int64_t now_ns);
  // Face an odometry-frame heading.
  void StartHeading(double heading_rad, std::int64_t now_ns);

  // kFailed when nothing to face was given or the timeout passed.
  RoutineStep Step(const DriveContext& ctx);

 private:
  std::optional<Eigen::Vector2d> target_;
  std::optional<double> heading_rad_;
  std::int64_t start_ns_ = 0;
};

}  // namespace overwatch::behavior
