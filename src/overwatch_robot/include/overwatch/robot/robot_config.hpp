#pragma once
// One robot model's calibration: what the simulator simulates and the behavior assumes about
// a robot's base, pan-tilt cameras, sonar ring and LADAR. Read from a robot config YAML
// (config/robots/atrv_jr.yaml, the ATRV-Jr of ARL-MR-589, is the installed default), loaded
// once and validated at load, by the simulator and the behavior alike. What is only
// simulation (noise, dropouts, gain drift, sub-steps) is sim::SimOptions, not here.
//
// No defaults: every value comes from the file; a default-constructed RobotConfig is invalid.
// Units: metres, seconds, radians (the file gives sonar mount yaws in degrees). Body frame
// (REP-103): x forward, y left, angles CCW from forward.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "overwatch/robot/sensors.hpp"
#include "overwatch/util/config_error.hpp"

namespace overwatch::robot {

// Skid-steer base.
struct BaseConfig {
  double radius_m = 0;                  // collision circle; (0.1, 1]
  double width_m = 0;                   // track width (wheel and odometry model); (0.1, 2]
  double length_m = 0;                  // (0.1, 2]
  double height_m = 0;                  // how tall others see it; (0.05, 3]
  double max_speed_mps = 0;             // |v| limit; (0, 3]
  double max_yaw_rate_radps = 0;        // |w| limit; (0, 3]
  double max_linear_accel_mps2 = 0;     // (0, 10]
  double max_angular_accel_radps2 = 0;  // (0, 30]
};

// Both pan-tilt cameras alike (0 = left at +lateral_offset_m, 1 = right at -lateral_offset_m);
// tilt fixed level; pinhole, square pixels.
struct CameraConfig {
  int width_px = 0;               // [16, 4096]
  int height_px = 0;              // [16, 4096]
  double hfov_rad = 0;            // horizontal field of view; (0.1, 2.6]
  double mount_forward_m = 0;     // body x of both cameras; [-1, 1]
  double lateral_offset_m = 0;    // [0, 1]
  double mount_height_m = 0;      // optical centre above the floor; (0.05, 3]
  double pan_min_rad = 0;         // reachable pan, + = left; [-pi, 0]
  double pan_max_rad = 0;         // [0, pi]
  double pan_rate_radps = 0;      // slew rate toward the commanded pan; (0, 20]
};

// Which face of the body a sonar looks out of (CheckSonar groups ranges by it).
enum class SonarSide : std::uint8_t { kFront, kRear, kLeft, kRight };
std::string_view to_string(SonarSide side);

struct SonarMount {
  double x_m = 0;      // mount position, body frame; each in [-2, 2]
  double y_m = 0;
  double yaw_rad = 0;  // beam axis, body frame; [-pi, pi] (the file: yaw_deg)
  SonarSide side = SonarSide::kFront;
};

// The sonar ring: kNumSonars transducers (the count SonarRing.idl carries), one beam cone each.
struct SonarLayout {
  std::array<SonarMount, kNumSonars> mounts{};
  double beam_width_rad = 0;  // full cone of every sonar; (0, pi)
  double min_range_m = 0;     // nearer echoes read this (the near field saturates); [0, max)
  double max_range_m = 0;     // no echo beyond this; (0, 20]
  SonarSide SideOf(int index) const;  // precondition: 0 <= index < kNumSonars
};

// Single-line LADAR, mounted level at body (mount_forward_m, 0). When not fitted the other
// fields are not read (and may be left out of the file).
struct LadarConfig {
  bool fitted = false;
  int beams = 0;               // [2, 4096]
  double fov_rad = 0;          // beams span [-fov/2, +fov/2]; (0, 2 pi]
  double range_min_m = 0;      // [0, range_max_m)
  double range_max_m = 0;      // (0, 100]
  double mount_forward_m = 0;  // [-1, 1]
};

struct RobotConfig {
  std::string model;   // e.g. "ATRV-Jr"; non-empty
  std::string source;  // the file it came from (or the name given to ParseRobotConfigText)
  BaseConfig base;
  CameraConfig camera;
  SonarLayout sonar;
  LadarConfig ladar;
  // Throws util::OptionError naming the field by its YAML key ("camera.hfov_rad",
  // "sonar.mounts[3].x_m") and its allowed range.
  void Validate() const;
};

// Which calibration each robot of a run has: one config for every robot (a team of one model),
// optionally another for some robots by name (a mixed team; an arena may name them).
class RobotConfigs {
 public:
  RobotConfigs() = default;                           // every robot: an empty (invalid) config
  RobotConfigs(RobotConfig every) : every_(std::move(every)) {}  // NOLINT: implicit on purpose
  void Set(const std::string& robot, RobotConfig config);
  const RobotConfig& For(const std::string& robot) const;
  const RobotConfig& every() const { return every_; }
  RobotConfig& every() { return every_; }
  void Validate() const;  // every config, as RobotConfig::Validate

 private:
  RobotConfig every_;
  std::map<std::string, RobotConfig> by_robot_;
};

// A bad robot config file: "<file>: <key>: <problem>" (util::ConfigError).
class RobotConfigError : public util::ConfigError {
 public:
  using util::ConfigError::ConfigError;
};

// Reads and validates a robot config (format: docs/simulator.md, "Robot configs"). Every key is
// required (ladar's only when fitted); unknown keys, wrong types and values Validate() rejects
// throw RobotConfigError, never anything else.
RobotConfig LoadRobotConfig(const std::string& path);
RobotConfig ParseRobotConfigText(const std::string& yaml_text, const std::string& source);

// The installed default: <prefix>/share/overwatch_robot/config/robots/atrv_jr.yaml.
std::string DefaultRobotConfigPath();

}  // namespace overwatch::robot
