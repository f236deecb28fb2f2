// Stopping conditions of the movement routines (ARL-MR-589 3.3) on synthetic sonar and frames.
#include <gtest/gtest.h>

#include <cmath>

#include "overwatch/core/behavior/move_into_open.hpp"
#include "overwatch/core/behavior/move_to_wall.hpp"
#include "overwatch/core/behavior/move_to_waypoint.hpp"
#include "overwatch/core/behavior/orient_vehicle.hpp"
#include "overwatch/core/behavior/rotate_into_wall.hpp"
#include "routine_rig.hpp"

namespace overwatch::behavior {
namespace {

using testing::RoutineRig;
using testing::TestBeacon;
using testing::TestScene;
using testing::TestWall;

TestScene BeaconOnWall(double x = 8.0) {
  TestScene scene;
  scene.walls.push_back({{x + 0.05, -4.0}, {x + 0.05, 4.0}, false});
  scene.beacon = TestBeacon{{x, 0.0}, M_PI, 0.6, 0.5};
  return scene;
}

TEST(OrientVehicle, EndsFacingTheTargetAndStill) {
  RoutineRig rig(TestScene{}, Pose2D{0, 0, 0});
  OrientVehicle orient;
  orient.StartFacing({5.0, 3.0}, rig.model.now_ns());
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return orient.Step(c); }, 20),
            RoutineStatus::kDone);
  EXPECT_NEAR(rig.world.pose().yaw_rad, std::atan2(3.0, 5.0), OrientVehicle::kToleranceRad);
  EXPECT_NEAR(rig.world.pose().x_m, 0.0, 1e-9);  // turned in place
}

TEST(MoveToWall, HeadOnStopsAboutFifteenInchesFromTheWall) {
  TestScene scene;
  scene.walls.push_back({{4.0, -2.0}, {4.0, 2.0}, true});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  CoverGoal goal;
  goal.wall = {{4.0, 1.0}, {4.0, -1.0}};
  goal.goal = {3.4, 0.0};
  MoveToWall routine;
  routine.Start(goal, rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 40),
            RoutineStatus::kDone);
  const double front_gap = 4.0 - (rig.world.pose().x_m + 0.40);
  EXPECT_NEAR(front_gap, rig.options.wall_stop_m, 0.02);
  EXPECT_NEAR(front_gap, 0.381, 0.06);          // "about 15 in"
  EXPECT_LE(4.0 - rig.world.pose().x_m, 0.75);  // centre well inside the 0.8 m cover radius
}

TEST(MoveToWall, BesideAWallItStopsAtTheGoal) {
  TestScene scene;
  scene.walls.push_back({{3.0, -0.8}, {4.2, -0.8}, true});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  CoverGoal goal;
  goal.wall = {{4.2, -0.8}, {3.0, -0.8}};
  goal.goal = {3.7, -0.2};
  MoveToWall routine;
  routine.Start(goal, rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 40),
            RoutineStatus::kDone);
  EXPECT_LT((rig.world.pose().position() - goal.goal).norm(), 0.15);
  EXPECT_GT(rig.min_clearance_m, 0.45);
}

// The wall's end nearer than its estimate put it, beside the goal (squad seed 10): the goal is
// out of reach of the collision circle, and the end is not ahead of the front sonars. Held
// within reach, the approach is done, not left running until StuckMonitor backs the robot out.
TEST(MoveToWall, HeldShortOfAGoalBesideTheWallsEndItIsDone) {
  TestScene scene;
  scene.walls.push_back({{2.0, 0.44}, {2.0, 1.6}, true});
  RoutineRig rig(scene, Pose2D{0.0, 0.0, 0.0});
  rig.safety_layer = true;
  CoverGoal goal;
  goal.wall = {{2.3, 0.2}, {2.3, 1.6}};  // estimated 0.3 m farther, and longer
  goal.goal = {1.95, 0.0};
  MoveToWall routine;
  routine.Start(goal, rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 20),
            RoutineStatus::kDone);
  const double to_goal = (rig.world.pose().position() - goal.goal).norm();
  EXPECT_GT(to_goal, MoveToWall::kArrivedM);  // not arrived: held
  EXPECT_LT(to_goal, MoveToWall::kPassedM);
  EXPECT_GT(rig.min_clearance_m, rig.options.robot.base.radius_m);
}

TEST(MoveToWall, AnObstacleShortOfTheWallIsAProblem) {
  TestScene scene;
  scene.walls.push_back({{2.0, -2.0}, {2.0, 2.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  CoverGoal goal;
  goal.wall = {{5.6, 1.0}, {5.6, -1.0}};
  goal.goal = {5.0, 0.0};
  MoveToWall routine;
  routine.Start(goal, rig.model);
  EXPECT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 40),
            RoutineStatus::kFailed);
  EXPECT_GT(rig.min_clearance_m, 0.6);
}

TEST(MoveIntoOpen, DrivesOnAlongAWallUntilThirtyInchesClear) {
  TestScene scene;
  scene.walls.push_back({{-2.0, 0.6}, {0.5, 0.6}, true});  // on the left, ending just ahead
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  MoveIntoOpen routine;
  routine.Start(rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 30),
            RoutineStatus::kDone);
  EXPECT_GE(rig.model.sonar().nearest_m(), rig.options.open_clearance_m);
  EXPECT_GT(rig.world.pose().x_m, 0.5);
}

TEST(MoveIntoOpen, TurnsAwayFromAWallAhead) {
  TestScene scene;
  scene.walls.push_back({{0.8, -3.0}, {0.8, 3.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  MoveIntoOpen routine;
  routine.Start(rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 40),
            RoutineStatus::kDone);
  EXPECT_GE(rig.model.sonar().nearest_m(), rig.options.open_clearance_m);
  EXPECT_GT(rig.min_clearance_m, 0.4);
}

TEST(MoveIntoOpen, AlreadyInTheOpenIsDoneAtOnce) {
  RoutineRig rig(TestScene{}, Pose2D{0, 0, 0});
  MoveIntoOpen routine;
  routine.Start(rig.model);
  EXPECT_EQ(routine.Step(rig.Context()).status, RoutineStatus::kDone);
}

TEST(RotateIntoWall, EndsParallelWithTheWallOnTheChosenSide) {
  TestScene scene;
  scene.walls.push_back({{-2.0, 0.6}, {2.0, 0.6}, true});
  RoutineRig rig(scene, Pose2D{0, 0, 1.2});
  RotateIntoWall routine;
  routine.Start(0.0, true, rig.model.now_ns());
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 20),
            RoutineStatus::kDone);
  EXPECT_NEAR(rig.world.pose().yaw_rad, 0.0, 0.05);
}

TEST(RotateIntoWall, SquaresUpOnTheSideSonars) {
  TestScene scene;
  scene.walls.push_back({{-2.0, 0.6}, {2.0, 0.6}, true});
  RoutineRig rig(scene, Pose2D{0, 0, 1.0});
  RotateIntoWall routine;
  routine.Start(0.15, true, rig.model.now_ns());  // the cameras' wall estimate is 9 deg off
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 20),
            RoutineStatus::kDone);
  EXPECT_NEAR(rig.world.pose().yaw_rad, 0.0, 0.07);
}

TEST(MoveToWaypoint, StopsNearTheBeaconBesideIt) {
  RoutineRig rig(BeaconOnWall(8.0), Pose2D{0, 0, 0});
  ASSERT_TRUE(rig.model.endpoint());
  MoveToWaypoint routine;
  routine.Start(WayPointSide::kLeft, rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 80),
            RoutineStatus::kDone);
  const double range = (rig.world.pose().position() - Eigen::Vector2d(8.0, 0.0)).norm();
  EXPECT_LT(range, 1.5);
  EXPECT_GT(range, 0.5);
  EXPECT_LT(rig.world.pose().y_m, 0.0);  // beacon kept on the left: parked to its right
  EXPECT_GT(rig.min_clearance_m, 0.5);
}

TEST(MoveToWaypoint, SidestepsAnObstacleOnTheWay) {
  RoutineRig rig(BeaconOnWall(8.0), Pose2D{0, 0, 0});
  ASSERT_TRUE(rig.model.endpoint());
  // An obstacle appears in the way (and hides the beacon: dead reckoning until past it).
  rig.world.scene().walls.push_back({{4.0, -0.5}, {4.0, 0.7}, false});
  MoveToWaypoint routine;
  routine.Start(WayPointSide::kRight, rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 120),
            RoutineStatus::kDone);
  EXPECT_LT((rig.world.pose().position() - Eigen::Vector2d(8.0, 0.0)).norm(), 1.5);
  EXPECT_GT(rig.min_clearance_m, 0.4);
}

// The same obstacle, remembered by the obstacle memory as it comes within a metre or so: the
// robot steers around it on the way (FreeHeading) instead of driving up to it and sidestepping,
// and keeps a body's margin from it (the long final dashes of the benchmarks, medium_2026_000:
// into an obstacle, held, backed off, again, for 198 s).
TEST(MoveToWaypoint, SteersAroundAnObstacleOnTheWayWithoutStopping) {
  RoutineRig rig(BeaconOnWall(8.0), Pose2D{0, 0, 0});
  ASSERT_TRUE(rig.model.endpoint());
  rig.world.scene().walls.push_back({{4.0, -1.5}, {4.0, 1.0}, false});  // 2.5 m across the way
  rig.safety_layer = true;
  MoveToWaypoint routine;
  routine.Start(WayPointSide::kRight, rig.model);
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return routine.Step(c); }, 120),
            RoutineStatus::kDone);
  // Driving up to it, sidestepping and driving on took 37.0 s of sim time; around it, 28.3 s.
  EXPECT_LT(rig.model.now_ns() * 1e-9, 32.0);
  EXPECT_EQ(routine.sidesteps(), 0);
  EXPECT_LT((rig.world.pose().position() - Eigen::Vector2d(8.0, 0.0)).norm(), 1.5);
  EXPECT_GT(rig.min_clearance_m, 0.5);
}

}  // namespace
}  // namespace overwatch::behavior
