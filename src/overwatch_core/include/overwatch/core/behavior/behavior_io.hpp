#pragma once
// The seam between the bounding-overwatch behavior and whatever runs it: the in-process mission
// runner (overwatch_mission) and the DDS behavior node (overwatch_nodes) fill the same Inputs and
// apply the same Outputs. Time is passed in; the behavior never reads a clock.
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "overwatch/core/geometry/pose.hpp"
#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::behavior {

inline constexpr int kNumCameras = 2;  // 0 = left, 1 = right

// Figure 1 of ARL-MR-589.
enum class State : std::uint8_t { kStart, kBoundForward, kWatch, kEnd };
std::string_view to_string(State s);

// One camera frame: CV_8UC3 RGB, with the pan angle at capture (radians, + = left).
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

// Everything new since the previous Step. Empty optionals mean "no new sample".
struct Inputs {
  std::int64_t now_ns = 0;                // the run's clock (sim time)
  std::optional<sonar::SonarRing> sonar;  // metres, by sonar index
  std::optional<double> compass_yaw_rad;  // world yaw, noisy
  std::optional<Odometry2D> odometry;     // drifting
  std::array<std::optional<CameraFrame>, kNumCameras> frames;
  std::optional<LadarScan> ladar;
  std::vector<protocol::RobotMessage> inbox;  // companion's messages, in order
};

// Commands for this tick. The runner holds them until the next Step.
struct Outputs {
  Twist2D cmd_vel;                                // body frame
  std::array<double, kNumCameras> pan_cmd_rad{};  // absolute pan targets, + = left
  std::vector<protocol::RobotMessage> outbox;     // to publish on this robot's line
  // Which cameras the behavior wants frames from at the next camera tick (the seed's GetImage
  // period: a runner may skip rendering or converting frames nobody reads).
  std::array<bool, kNumCameras> want_frames{true, true};
  State state = State::kStart;
  bool state_changed = false;  // true on the tick a transition happened
};

}  // namespace overwatch::behavior
