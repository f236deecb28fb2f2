#include "sim_checks.hpp"

#include <cmath>
#include <string>

#include "fuzz_check.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::fuzz {
namespace {

bool Finite(const Pose2D& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

void CheckSensors(sim::World& world, const std::string& robot, bool render) {
  const robot::RobotConfig& c = world.robot_config(robot);
  for (const double r : world.Sonar(robot)) {
    OW_FUZZ_CHECK(std::isinf(r) ? r > 0 : r >= c.sonar.min_range_m && r <= c.sonar.max_range_m,
                  robot + " sonar reads " + std::to_string(r));
  }
  const robot::LadarScan scan = world.Ladar(robot);
  const std::size_t beams = c.ladar.fitted ? static_cast<std::size_t>(c.ladar.beams) : 0;
  OW_FUZZ_CHECK(scan.ranges_m.size() == beams, robot + ": " + std::to_string(scan.ranges_m.size()));
  for (const float r : scan.ranges_m) {
    OW_FUZZ_CHECK(!std::isnan(r) && r >= 0, robot + " LADAR reads " + std::to_string(r));
  }
  OW_FUZZ_CHECK(std::isfinite(world.Compass(robot)), robot);
  OW_FUZZ_CHECK(Finite(world.Odometry(robot).pose), robot);
  OW_FUZZ_CHECK(Finite(world.Truth(robot).pose), robot);
  if (!render) return;
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    const robot::CameraFrame frame = world.RenderCamera(robot, camera);
    OW_FUZZ_CHECK(frame.rgb.type() == CV_8UC3 && frame.rgb.cols == c.camera.width_px &&
                      frame.rgb.rows == c.camera.height_px,
                  robot + " frame " + std::to_string(frame.rgb.cols) + "x" +
                      std::to_string(frame.rgb.rows));
  }
}

}  // namespace

const sim::Arena& Lab() {
  static const sim::Arena arena = sim::LoadArena(OVERWATCH_FUZZ_ARENAS_DIR "/lab.yaml");
  return arena;
}

const robot::RobotConfig& SmallCameraRobot() {
  static const robot::RobotConfig config = [] {
    robot::RobotConfig c = robot::LoadRobotConfig(OVERWATCH_FUZZ_ROBOTS_DIR "/atrv_jr.yaml");
    c.camera.width_px = 64;
    c.camera.height_px = 48;
    return c;
  }();
  return config;
}

void DriveAndSense(sim::World& world, bool render) {
  for (const std::string& robot : world.robot_names()) {
    world.SetCommand(robot, {0.5, 0.8});
    world.SetPan(robot, 0, 1.0);
    world.SetPan(robot, 1, -1.0);
  }
  world.Step(0.3);
  for (const std::string& robot : world.robot_names()) CheckSensors(world, robot, render);
}

}  // namespace overwatch::fuzz
