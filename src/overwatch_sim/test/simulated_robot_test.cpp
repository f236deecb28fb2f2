// SimulatedRobot: the simulator's robot::Robot reads and commands exactly what the World does,
// stamped with the World's time.
#include "overwatch/sim/simulated_robot.hpp"

#include <gtest/gtest.h>

#include "sim_test_util.hpp"

namespace overwatch::sim {
namespace {

using test::AtrvJr;
using test::Ideal;
using test::Room;

TEST(SimulatedRobot, SamplesTheWorldsRobotAtTheWorldsTime) {
  World world(Room("  r4: [2.0, 2.0, 0]\n  r5: [2.0, 3.2, 0]\n"), Ideal(), AtrvJr(), 1);
  World twin(Room("  r4: [2.0, 2.0, 0]\n  r5: [2.0, 3.2, 0]\n"), Ideal(), AtrvJr(), 1);
  SimulatedRobot r4(world, "r4");
  robot::Robot& robot = r4;  // used through the interface, as every runner does
  robot.SetCommand({0.3, 0.1});
  robot.SetPan(0, 0.5);
  twin.SetCommand("r4", {0.3, 0.1});
  twin.SetPan("r4", 0, 0.5);
  world.Step(1.0);
  twin.Step(1.0);
  EXPECT_EQ(robot.name(), "r4");
  const robot::Stamped<robot::SonarRing> sonar = robot.ReadSonar();
  EXPECT_EQ(sonar.stamp_ns, world.time_ns());
  EXPECT_EQ(sonar.value, twin.Sonar("r4"));
  EXPECT_EQ(robot.ReadCompass().value, twin.Compass("r4"));
  EXPECT_EQ(robot.ReadOdometry().value.pose.x_m, twin.Odometry("r4").pose.x_m);
  EXPECT_EQ(robot.ReadPan(0).value, twin.Pan("r4", 0));
  const robot::CameraFrame frame = robot.GrabFrame(0);
  EXPECT_EQ(frame.stamp_ns, world.time_ns());
  EXPECT_EQ(cv::norm(frame.rgb, twin.RenderCamera("r4", 0).rgb, cv::NORM_INF), 0);
  const auto scan = robot.ReadLadar();
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->value.ranges_m, twin.Ladar("r4").ranges_m);
  EXPECT_EQ(r4.Truth().pose.x_m, twin.Truth("r4").pose.x_m);
  EXPECT_EQ(r4.now_ns(), world.time_ns());
}

TEST(SimulatedRobot, ARobotWithoutLadarReadsNone) {
  robot::RobotConfig without = AtrvJr();
  without.ladar.fitted = false;
  World world(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), without, 1);
  EXPECT_FALSE(SimulatedRobot(world, "r4").ReadLadar().has_value());
}

TEST(SimulatedRobot, EachRobotHasItsOwnCalibration) {
  robot::RobotConfigs configs(AtrvJr());
  robot::RobotConfig narrow = AtrvJr();
  narrow.camera.width_px = 160;
  narrow.camera.height_px = 120;
  configs.Set("r5", narrow);
  World world(Room("  r4: [2.0, 2.0, 0]\n  r5: [2.0, 3.2, 0]\n"), Ideal(), configs, 1);
  EXPECT_EQ(SimulatedRobot(world, "r4").GrabFrame(0).rgb.cols, 320);
  EXPECT_EQ(SimulatedRobot(world, "r5").GrabFrame(0).rgb.cols, 160);
}

TEST(SimulatedRobot, UnknownRobotsAndCamerasThrow) {
  World world(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  EXPECT_THROW(SimulatedRobot(world, "r9"), std::out_of_range);
  SimulatedRobot r4(world, "r4");
  EXPECT_THROW(r4.GrabFrame(2), std::out_of_range);
  EXPECT_THROW(r4.SetPan(-1, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace overwatch::sim
