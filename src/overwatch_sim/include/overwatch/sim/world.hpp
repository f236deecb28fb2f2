#pragma once
// The simulated world that stands in for the robots' hardware: arena, skid-steer bases, sonar
// ring, two pan-tilt cameras, compass, odometry and an optional line LADAR per robot. Each
// robot is built as its robot config says (base, cameras, sonar layout, LADAR); SimOptions add
// what is only simulation (noise, dropouts, gain drift, sub-steps). One robot of it, as a
// robot::Robot, is a SimulatedRobot (simulated_robot.hpp).
//
// Contract: deterministic. The same Arena, SimOptions, robot configs and seed give bit-identical
// sensor data for the same sequence of calls. Time advances only through Step(); nothing reads
// a clock.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/robot/sensors.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/sim_options.hpp"

namespace overwatch::sim {

// What only the simulator knows, for reports and tests.
struct GroundTruth {
  Pose2D pose;
  Twist2D velocity;      // actual body velocity after limits and collisions
  double distance_m = 0; // path length driven
  int collisions = 0;    // contacts with walls, obstacles or the other robot
};

class World {
 public:
  // robots.For(name) is the calibration of the arena's robot `name`. Throws
  // std::invalid_argument when options or a robot config are invalid, or when the arena breaks
  // the rules of ValidateArena with robot_clearance_m = the largest base.radius_m.
  World(const Arena& arena, const SimOptions& options, const robot::RobotConfigs& robots,
        std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;  // a moved-from World may only be destroyed or assigned to
  World& operator=(World&&) noexcept;

  std::vector<std::string> robot_names() const;  // arena order
  double time_s() const;
  std::int64_t time_ns() const;

  // Advances physics (bases, pan units, intruders) by dt_s >= 0, in sub-steps of at most
  // options.physics.max_substep_s. Throws std::invalid_argument for negative or non-finite dt_s.
  void Step(double dt_s);

  // Actuators. Unknown robot names and camera indices outside [0, robot::kNumCameras) throw
  // std::out_of_range. Commands are clamped to the robot's base limits and held until replaced;
  // pan targets are clamped to its pan limits and reached at its camera.pan_rate_radps.
  void SetCommand(const std::string& robot, const Twist2D& cmd);
  void SetPan(const std::string& robot, int camera, double pan_rad);

  // Sensors, sampled at the current time.
  robot::SonarRing Sonar(const std::string& robot);
  double Compass(const std::string& robot);
  Odometry2D Odometry(const std::string& robot) const;
  double Pan(const std::string& robot, int camera) const;
  robot::CameraFrame RenderCamera(const std::string& robot, int camera);
  // Same frame as RenderCamera, reusing frame.rgb's buffer when it has the right size (the
  // caller must not hold shallow copies of frame.rgb it still reads).
  void RenderCameraInto(const std::string& robot, int camera, robot::CameraFrame& frame);
  // A robot without a LADAR fitted gets a scan with no ranges.
  robot::LadarScan Ladar(const std::string& robot);

  GroundTruth Truth(const std::string& robot) const;
  const Arena& arena() const;
  const SimOptions& options() const;
  const robot::RobotConfig& robot_config(const std::string& robot) const;

  // Ground truth for tests, reports and pictures.
  Pose2D CameraPose(const std::string& robot, int camera) const;  // world position, optical yaw
  double CameraFocalPx(const std::string& robot) const;           // pinhole focal length, pixels
  std::vector<Eigen::Vector2d> IntruderPositions() const;         // arena order

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overwatch::sim
