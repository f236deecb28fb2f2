#pragma once
// What a robot's sensors deliver, as every consumer sees it: the behavior (its Inputs), the
// simulator, the world IPC, the bridge and the DDS conversions. Plain values; frames and units
// as stated per type. Body frame: x forward, y left, angles CCW (REP-103).
#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace overwatch::robot {

// The pan-tilt cameras of a robot: 0 = left, 1 = right.
inline constexpr int kNumCameras = 2;

// One camera frame: CV_8UC3 RGB, with the pan angle at capture (radians, + = left) and the
// stamp on the robot's clock (nanoseconds).
struct CameraFrame {
  cv::Mat rgb;
  std::int64_t stamp_ns = 0;
  double pan_rad = 0;
};

// A single-line LADAR scan (sensor_msgs/LaserScan semantics, body frame).
struct LadarScan {
  double angle_min_rad = 0;
  double angle_increment_rad = 0;
  double range_max_m = 0;
  std::vector<float> ranges_m;  // +inf or > range_max_m: no return
};

// The sonar ring: one range per transducer, metres, by sonar index (its mount: SonarLayout in
// robot_config.hpp). The count is the one SonarRing.idl carries on the wire (SONAR_COUNT).
// A reading that is not finite means "no echo".
inline constexpr int kNumSonars = 17;
using SonarRing = std::array<double, kNumSonars>;

// A reading and the robot-clock time it was taken at (nanoseconds: sim time in the simulator,
// the robot's own clock on hardware).
template <typename T>
struct Stamped {
  T value{};
  std::int64_t stamp_ns = 0;
};

}  // namespace overwatch::robot
