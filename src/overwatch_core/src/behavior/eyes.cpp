#include "overwatch/core/behavior/eyes.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {

double PanToward(const WorldModel& world, const Eigen::Vector2d& target, int camera,
                 const robot::CameraConfig& calibration) {
  const CameraPose mount = CameraPoseAt(world.pose(), camera, 0.0, calibration);
  const Eigen::Vector2d d = target - mount.position;
  const double pan = vision::AngleDifference(std::atan2(d.y(), d.x()), world.pose().yaw_rad);
  return std::clamp(pan, calibration.pan_min_rad, calibration.pan_max_rad);
}

std::optional<double> KeepEyesOnWaypoint(const WorldModel& world, int camera,
                                         const robot::CameraConfig& calibration) {
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (!endpoint) return std::nullopt;
  return PanToward(world, *endpoint, camera, calibration);
}

std::optional<double> GetWayPointBearing(const WorldModel& world) {
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (!endpoint || !world.has_compass()) return std::nullopt;
  const Eigen::Vector2d d = *endpoint - world.pose().position();
  return world.ToAbsolute(std::atan2(d.y(), d.x()));
}

bool FreshFrameAt(const WorldModel& world, int camera, double pan_rad, double tolerance_rad) {
  const FrameRecord* frame = world.frame(camera);
  return frame && frame->fresh && std::abs(frame->pan_rad - pan_rad) <= tolerance_rad;
}

BeaconSearch::BeaconSearch(const robot::CameraConfig& calibration) : calibration_(calibration) {
  const double step_rad = 0.85 * calibration_.hfov_rad;
  const double reach = std::max(calibration_.pan_max_rad, -calibration_.pan_min_rad);
  steps_ = 1 + static_cast<int>(std::ceil(reach / step_rad));
}

std::array<double, robot::kNumCameras> BeaconSearch::PansFor(int step) const {
  const double step_rad = 0.85 * calibration_.hfov_rad;
  return {std::min(calibration_.pan_max_rad, step * step_rad),
          std::max(calibration_.pan_min_rad, -step * step_rad)};
}

std::array<double, robot::kNumCameras> BeaconSearch::Step(const WorldModel& world,
                                                   const std::array<bool, robot::kNumCameras>& use) {
  std::array<double, robot::kNumCameras> pans = PansFor(step_);
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    const auto c = static_cast<std::size_t>(camera);
    if (!use[c] || FreshFrameAt(world, camera, pans[c])) seen_[c] = true;
  }
  if (seen_[0] && seen_[1]) {
    seen_ = {};
    step_ = (step_ + 1) % steps_;
    if (step_ == 0) ++sweeps_;
    pans = PansFor(step_);
  }
  return pans;
}

}  // namespace overwatch::behavior
