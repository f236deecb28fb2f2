#include "overwatch/robot/robot_config.hpp"

#include <cassert>
#include <string>

#include "overwatch/util/option_error.hpp"
#include "overwatch/util/require.hpp"

namespace overwatch::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

void Open(const std::string& key, double value, double lo, double hi) {
  util::RequireInRange(key, value, util::Range::OpenLow(lo, hi));
}
void Closed(const std::string& key, double value, double lo, double hi) {
  util::RequireInRange(key, value, util::Range::Closed(lo, hi));
}

void ValidateBase(const BaseConfig& b) {
  Open("base.radius_m", b.radius_m, 0.1, 1.0);
  Open("base.width_m", b.width_m, 0.1, 2.0);
  Open("base.length_m", b.length_m, 0.1, 2.0);
  Open("base.height_m", b.height_m, 0.05, 3.0);
  Open("base.max_speed_mps", b.max_speed_mps, 0.0, 3.0);
  Open("base.max_yaw_rate_radps", b.max_yaw_rate_radps, 0.0, 3.0);
  Open("base.max_linear_accel_mps2", b.max_linear_accel_mps2, 0.0, 10.0);
  Open("base.max_angular_accel_radps2", b.max_angular_accel_radps2, 0.0, 30.0);
}

void ValidateCamera(const CameraConfig& c) {
  Closed("camera.width_px", c.width_px, 16, 4096);
  Closed("camera.height_px", c.height_px, 16, 4096);
  Open("camera.hfov_rad", c.hfov_rad, 0.1, 2.6);
  Closed("camera.mount_forward_m", c.mount_forward_m, -1.0, 1.0);
  Closed("camera.lateral_offset_m", c.lateral_offset_m, 0.0, 1.0);
  Open("camera.mount_height_m", c.mount_height_m, 0.05, 3.0);
  Closed("camera.pan_min_rad", c.pan_min_rad, -kPi, 0.0);
  Closed("camera.pan_max_rad", c.pan_max_rad, 0.0, kPi);
  Open("camera.pan_rate_radps", c.pan_rate_radps, 0.0, 20.0);
}

void ValidateSonar(const SonarLayout& s) {
  util::RequireInRange("sonar.beam_width_rad", s.beam_width_rad, util::Range::OpenLow(0.0, kPi));
  if (s.beam_width_rad >= kPi) {
    throw util::OptionError("sonar.beam_width_rad", util::FormatNumber(s.beam_width_rad),
                            "must be < pi");
  }
  Open("sonar.max_range_m", s.max_range_m, 0.0, 20.0);
  Closed("sonar.min_range_m", s.min_range_m, 0.0, s.max_range_m);
  if (s.min_range_m >= s.max_range_m) {
    throw util::OptionError("sonar.min_range_m", util::FormatNumber(s.min_range_m),
                            "must be < sonar.max_range_m = " + util::FormatNumber(s.max_range_m));
  }
  for (std::size_t i = 0; i < s.mounts.size(); ++i) {
    const std::string key = "sonar.mounts[" + std::to_string(i) + "].";
    Closed(key + "x_m", s.mounts[i].x_m, -2.0, 2.0);
    Closed(key + "y_m", s.mounts[i].y_m, -2.0, 2.0);
    Closed(key + "yaw_rad", s.mounts[i].yaw_rad, -kPi, kPi);
  }
}

void ValidateLadar(const LadarConfig& l) {
  if (!l.fitted) return;
  Closed("ladar.beams", l.beams, 2, 4096);
  Open("ladar.fov_rad", l.fov_rad, 0.0, 2 * kPi);
  Open("ladar.range_max_m", l.range_max_m, 0.0, 100.0);
  Closed("ladar.range_min_m", l.range_min_m, 0.0, l.range_max_m);
  if (l.range_min_m >= l.range_max_m) {
    throw util::OptionError("ladar.range_min_m", util::FormatNumber(l.range_min_m),
                            "must be < ladar.range_max_m = " + util::FormatNumber(l.range_max_m));
  }
  Closed("ladar.mount_forward_m", l.mount_forward_m, -1.0, 1.0);
}

}  // namespace

std::string_view to_string(SonarSide side) {
  switch (side) {
    case SonarSide::kFront: return "front";
    case SonarSide::kRear: return "rear";
    case SonarSide::kLeft: return "left";
    case SonarSide::kRight: return "right";
  }
  return "invalid";
}

SonarSide SonarLayout::SideOf(int index) const {
  assert(index >= 0 && index < kNumSonars);
  return mounts[static_cast<std::size_t>(index)].side;
}

void RobotConfig::Validate() const {
  if (model.empty()) throw util::OptionError("model", "must not be empty");
  ValidateBase(base);
  ValidateCamera(camera);
  ValidateSonar(sonar);
  ValidateLadar(ladar);
}

void RobotConfigs::Set(const std::string& robot, RobotConfig config) {
  by_robot_[robot] = std::move(config);
}

const RobotConfig& RobotConfigs::For(const std::string& robot) const {
  const auto it = by_robot_.find(robot);
  return it == by_robot_.end() ? every_ : it->second;
}

void RobotConfigs::Validate() const {
  every_.Validate();
  for (const auto& [robot, config] : by_robot_) config.Validate();
}

}  // namespace overwatch::robot
