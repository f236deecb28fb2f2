// Kinematic limits, collisions and the pan units.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "overwatch/sim/world.hpp"
#include "sim_test_util.hpp"

namespace overwatch::sim {
namespace {

using test::AtrvJr;

using test::Ideal;
using test::Room;

TEST(WorldDrive, SpeedYawRateAndAccelerationAreLimited) {
  World world(Room("  r4: [3.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  world.SetCommand("r4", {5.0, 9.0});
  world.Step(0.1);
  EXPECT_NEAR(world.Truth("r4").velocity.linear_mps, 0.1, 1e-9);    // 1 m/s^2
  EXPECT_NEAR(world.Truth("r4").velocity.angular_radps, 0.3, 1e-9); // 3 rad/s^2
  world.Step(2.0);
  EXPECT_NEAR(world.Truth("r4").velocity.linear_mps, 0.5, 1e-9);
  EXPECT_NEAR(world.Truth("r4").velocity.angular_radps, 1.2, 1e-9);
  world.SetCommand("r4", {-5.0, -9.0});
  world.Step(3.0);
  EXPECT_NEAR(world.Truth("r4").velocity.linear_mps, -0.5, 1e-9);
  EXPECT_NEAR(world.Truth("r4").velocity.angular_radps, -1.2, 1e-9);
  EXPECT_EQ(world.Truth("r4").collisions, 0);  // a 0.42 m circle fits in the room
}

TEST(WorldDrive, StraightLineMatchesKinematics) {
  World world(Room("  r4: [1.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  world.SetCommand("r4", {0.4, 0.0});
  // 40 sub-steps of 10 ms accelerating by 0.01 m/s each (semi-implicit Euler: 0.082 m), then
  // 4.6 s at 0.4 m/s.
  world.Step(5.0);
  EXPECT_NEAR(world.Truth("r4").pose.x_m, 1.0 + 0.082 + 0.4 * 4.6, 1e-6);
  EXPECT_NEAR(world.Truth("r4").pose.y_m, 2.0, 1e-9);
  EXPECT_NEAR(world.Truth("r4").distance_m, 0.082 + 0.4 * 4.6, 1e-6);
  EXPECT_NEAR(world.time_s(), 5.0, 1e-12);
  EXPECT_EQ(world.time_ns(), 5'000'000'000);
}

TEST(WorldDrive, RobotDrivenAtAWallStopsAtItWithOneCollision) {
  const SimOptions options = Ideal();
  World world(Room("  r4: [1.0, 2.0, 0]\n"), options, AtrvJr(), 1);
  world.SetCommand("r4", {0.5, 0.0});
  const double limit = 6.0 - AtrvJr().base.radius_m;
  for (int i = 0; i < 1000; ++i) {  // 20 s, pushing against the wall for most of it
    world.Step(0.02);
    ASSERT_LE(world.Truth("r4").pose.x_m, limit + 1e-9) << "t=" << world.time_s();
  }
  EXPECT_NEAR(world.Truth("r4").pose.x_m, limit, 1e-4);
  EXPECT_EQ(world.Truth("r4").collisions, 1);
  EXPECT_NEAR(world.Truth("r4").velocity.linear_mps, 0.0, 1e-12);
  world.SetCommand("r4", {-0.3, 0.0});  // back off, then hit it again: a second event
  world.Step(2.0);
  EXPECT_EQ(world.Truth("r4").collisions, 1);
  world.SetCommand("r4", {0.3, 0.0});
  world.Step(5.0);
  EXPECT_EQ(world.Truth("r4").collisions, 2);
}

TEST(WorldDrive, ThinCoverSegmentIsNeverCrossedEvenAtSlantAndLargeSteps) {
  World world(Room("  r4: [1.0, 1.6, 0.3]\n", "cover:\n  - [[3.0, 1.0], [3.0, 3.5]]\n"), Ideal(), AtrvJr(),
              1);
  world.SetCommand("r4", {0.5, 0.0});
  for (int i = 0; i < 40; ++i) {
    world.Step(0.5);  // many sub-steps per call
    ASSERT_LT(world.Truth("r4").pose.x_m, 3.0 - 0.39) << "t=" << world.time_s();
  }
  EXPECT_EQ(world.Truth("r4").collisions, 1);
}

TEST(WorldDrive, RobotsCollideWithEachOtherAndNeverOverlap) {
  World world(Room("  r4: [1.5, 2.0, 0]\n  r5: [4.5, 2.0, 180]\n"), Ideal(), AtrvJr(), 1);
  world.SetCommand("r4", {0.5, 0.0});
  world.SetCommand("r5", {0.5, 0.0});
  for (int i = 0; i < 500; ++i) {
    world.Step(0.02);
    const double gap = world.Truth("r5").pose.x_m - world.Truth("r4").pose.x_m;
    ASSERT_GE(gap, 0.8 - 1e-6) << "t=" << world.time_s();
  }
  EXPECT_EQ(world.Truth("r4").collisions, 1);
  EXPECT_EQ(world.Truth("r5").collisions, 1);
}

TEST(WorldDrive, IntrudersDoNotBlockOrCountAsCollisions) {
  World world(Room("  r4: [1.0, 2.0, 0]\n",
                   "cover: []\nintruders:\n  - {path: [[3, 2], [3, 2.1]], speed: 0}\n"),
              Ideal(), AtrvJr(), 1);
  world.SetCommand("r4", {0.5, 0.0});
  world.Step(8.0);
  EXPECT_GT(world.Truth("r4").pose.x_m, 4.0);
  EXPECT_EQ(world.Truth("r4").collisions, 0);
}

TEST(WorldDrive, PanSlewsAtItsRateAndIsClampedToItsLimits) {
  World world(Room("  r4: [3.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  world.SetPan("r4", 0, 1.0);
  world.SetPan("r4", 1, -10.0);
  world.Step(0.25);
  EXPECT_NEAR(world.Pan("r4", 0), 0.5, 1e-9);  // 2 rad/s
  EXPECT_NEAR(world.Pan("r4", 1), -0.5, 1e-9);
  world.Step(2.0);
  EXPECT_NEAR(world.Pan("r4", 0), 1.0, 1e-9);
  EXPECT_NEAR(world.Pan("r4", 1), AtrvJr().camera.pan_min_rad, 1e-9);
  EXPECT_NEAR(world.RenderCamera("r4", 0).pan_rad, 1.0, 1e-9);
}

TEST(WorldDrive, BadNamesIndicesAndStepsThrow) {
  World world(Room("  r4: [3.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  EXPECT_THROW(world.SetCommand("r9", {}), std::out_of_range);
  EXPECT_THROW(world.Truth("r9"), std::out_of_range);
  EXPECT_THROW(world.SetPan("r4", 2, 0.0), std::out_of_range);
  EXPECT_THROW(world.RenderCamera("r4", -1), std::out_of_range);
  EXPECT_THROW(world.Step(-0.1), std::invalid_argument);
  EXPECT_EQ(world.robot_names(), std::vector<std::string>{"r4"});
}

TEST(WorldDrive, InvalidOptionsAndStartsAreRejectedNamingTheField) {
  robot::RobotConfig fast = AtrvJr();
  fast.base.max_speed_mps = 5.0;
  try {
    World world(Room("  r4: [3.0, 2.0, 0]\n"), Ideal(), fast, 1);
    ADD_FAILURE() << "accepted max_speed_mps 5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("base.max_speed_mps"), std::string::npos) << e.what();
  }
  robot::RobotConfig big = AtrvJr();
  big.base.radius_m = 1.0;  // the start is 1.0 m from the west wall: touching
  EXPECT_THROW(World(Room("  r4: [1.0, 2.0, 0]\n"), Ideal(), big, 1), std::invalid_argument);
  big.base.radius_m = 0.6;  // starts 1.0 m apart, need 1.2
  EXPECT_THROW(World(Room("  r4: [2.0, 2.0, 0]\n  r5: [3.0, 2.0, 0]\n"), Ideal(), big, 1),
               std::invalid_argument);
  SimOptions coarse = Ideal();
  coarse.physics.max_substep_s = 0.1;
  EXPECT_THROW(World(Room("  r4: [3.0, 2.0, 0]\n"), coarse, AtrvJr(), 1), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::sim
