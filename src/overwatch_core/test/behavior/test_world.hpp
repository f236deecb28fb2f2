#pragma once
// A small deterministic world for the behavior's unit tests: a kinematic robot (commands are
// obeyed at once), walls as segments, the checkerboard beacon, and sensors rendered from them
// (sonar by ray casting along each mount's cone, level pinhole cameras by column casting).
// Not the simulator: just enough geometry to drive the routines with synthetic inputs.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/camera_geometry.hpp"

namespace overwatch::behavior::testing {

struct TestWall {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  bool yellow = true;  // cover; false: neutral grey
};

struct TestBeacon {
  Eigen::Vector2d at{10.0, 0.0};
  double facing_rad = 3.14159265358979;  // panel normal
  double side_m = 0.6;
  double centre_height_m = 0.5;
};

struct TestScene {
  std::vector<TestWall> walls;
  std::optional<TestBeacon> beacon;
  double wall_height_m = 1.0;
};

// Renders camera `pose` (level, calibration.mount_height_m above the floor) as a CV_8UC3 RGB frame.
cv::Mat RenderScene(const TestScene& scene, const CameraPose& pose,
                    const robot::CameraConfig& calibration, int width_px = 320, int height_px = 240);

class TestWorld {
 public:
  // The robot has `config`'s cameras and sonar ring.
  TestWorld(TestScene scene, Pose2D start, const robot::RobotConfig& config);

  // Sensors at the current time. Frames only for cameras marked in want (and when due).
  Inputs Sense(const std::array<bool, robot::kNumCameras>& want, bool frames_due = true);
  // Applies the outputs for dt_s: pans jump to their targets, the body follows cmd_vel.
  void Apply(const Outputs& out, double dt_s);

  const Pose2D& pose() const { return pose_; }
  std::int64_t now_ns() const { return now_ns_; }
  TestScene& scene() { return scene_; }
  Twist2D last_cmd() const { return velocity_; }
  std::vector<protocol::RobotMessage> inbox;  // delivered with the next Sense

 private:
  double RayDistance(const Eigen::Vector2d& from, double yaw_rad) const;

  TestScene scene_;
  Pose2D pose_;
  Twist2D velocity_;
  robot::CameraConfig calibration_;
  robot::SonarLayout sonar_;
  std::array<double, robot::kNumCameras> pan_{};
  std::int64_t now_ns_ = 0;
};

}  // namespace overwatch::behavior::testing
