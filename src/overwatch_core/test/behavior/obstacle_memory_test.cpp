// Issue 11: the short-term obstacle memory and the safety layer (obstacle_memory.hpp). The
// situation: a wall end the robot drives past ends up beside its front corner, where no sonar
// cone looks any more, and a turn toward the next goal swings the 0.4 m collision circle into it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "overwatch/core/behavior/obstacle_memory.hpp"
#include "robot_fixture.hpp"
#include "routine_rig.hpp"

namespace overwatch::behavior {
namespace {

using testing::RoutineRig;
using testing::TestScene;

constexpr double kRadiusM = 0.4;

// A wall running away to the left whose end is 0.55 m left of the robot's straight path.
TestScene WallEndBesideThePath() {
  TestScene scene;
  scene.walls.push_back({{2.0, 0.55}, {2.0, 3.0}, false});
  return scene;
}

// Drives straight along y = 0 until x reaches turn_at_x, then arcs left (0.3 m/s, 1 rad/s), the
// command passed through the safety layer when `safe`. Returns the least centre-to-wall distance.
double PassTheEndThenTurnInto(bool safe, double turn_at_x) {
  RoutineRig rig(WallEndBesideThePath(), Pose2D{0, 0, 0});
  rig.Run(
      [&](const DriveContext& c) {
        Twist2D cmd{0.3, c.world.pose().x_m < turn_at_x ? 0.0 : 1.0};
        if (safe) cmd = LimitBySafety(cmd, c.world.pose(), c.world.obstacles(), {kRadiusM, 0.06});
        return RoutineStep{cmd, RoutineStatus::kRunning};
      },
      12.0);
  return rig.min_clearance_m;
}

TEST(SafetyLayer, KeepsATurnOffAWallEndBesideTheFrontCorner) {
  // Unguarded, the arc clips the end (the situation is real)...
  EXPECT_LT(PassTheEndThenTurnInto(false, 1.9), kRadiusM);
  // ...guarded, the circle keeps at least most of the margin.
  EXPECT_GT(PassTheEndThenTurnInto(true, 1.9), kRadiusM + 0.03);
}

TEST(SafetyLayer, LeavesAClearPathAndTurnsInPlaceAlone) {
  RoutineRig rig(WallEndBesideThePath(), Pose2D{0, 0, 0});
  const Twist2D straight{0.3, 0.0};
  const Twist2D limited = LimitBySafety(straight, rig.model.pose(), rig.model.obstacles(), {});
  EXPECT_DOUBLE_EQ(limited.linear_mps, 0.3);  // the end is 0.15 m outside the circle's path
  const Twist2D spin{0.0, 1.0};
  EXPECT_DOUBLE_EQ(LimitBySafety(spin, rig.model.pose(), rig.model.obstacles(), {}).angular_radps,
                   1.0);
}

TEST(SafetyLayer, AlwaysLetsTheRobotBackAwayFromWhatItTouches) {
  TestScene scene;
  scene.walls.push_back({{0.6, -2.0}, {0.6, 2.0}, false});  // 0.2 m in front of the circle
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  const SafetyLimits wide{kRadiusM, 0.25};  // already inside this margin
  const Twist2D on = LimitBySafety({0.3, 0.0}, rig.model.pose(), rig.model.obstacles(), wide);
  const Twist2D back = LimitBySafety({-0.15, 0.0}, rig.model.pose(), rig.model.obstacles(), wide);
  EXPECT_EQ(on.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(back.linear_mps, -0.15);
}

// Momentum: a stop commanded now still travels a tick and a sonar cycle at the present speed,
// then decelerates. A creeping command that is safe from standstill is not safe at 0.5 m/s.
TEST(SafetyLayer, CountsTheStoppingDistanceOfThePresentSpeed) {
  TestScene scene;
  scene.walls.push_back({{0.6, -2.0}, {0.6, 2.0}, false});  // 0.2 m in front of the circle
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  SafetyLimits limits{kRadiusM, 0.06};
  EXPECT_GT(LimitBySafety({0.05, 0.0}, rig.model.pose(), rig.model.obstacles(), limits).linear_mps,
            0.0);
  limits.speed_now_mps = 0.5;  // stops within 0.5 * 0.15 + 0.5^2 / 2 = 0.2 m: no room left
  EXPECT_EQ(LimitBySafety({0.05, 0.0}, rig.model.pose(), rig.model.obstacles(), limits).linear_mps,
            0.0);
}

// The wall end is remembered where it was seen while it is in a blind spot of the ring.
TEST(ObstacleMemory, RemembersAWallEndTheConesNoLongerSee) {
  RoutineRig rig(WallEndBesideThePath(), Pose2D{0, 0, 0});
  rig.Run([](const DriveContext& c) {
    return RoutineStep{{c.world.pose().x_m < 1.65 ? 0.3 : 0.0, 0.0},
                       c.world.pose().x_m < 1.65 ? RoutineStatus::kRunning : RoutineStatus::kDone};
  }, 10.0);
  // Body frame of the end now: about (0.35, 0.55), 0.65 m from the centre, forward-left.
  double nearest = 1e9;
  for (const ObstacleMemory::Point& p : rig.model.obstacles().points()) {
    nearest = std::min(nearest, (p.at - Eigen::Vector2d(2.0, 0.55)).norm());
  }
  EXPECT_LT(nearest, 0.12);
}

TEST(ObstacleMemory, ForgetsWhatABeamLaterSeesThrough) {
  TestScene scene;
  scene.walls.push_back({{1.2, -0.3}, {1.2, 0.3}, false});  // 0.8 m ahead of the front sonars
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  ASSERT_FALSE(rig.model.obstacles().points().empty());
  rig.world.scene().walls.clear();  // it walks away (an intruder); the wall behind is 3 m off
  rig.world.scene().walls.push_back({{3.4, -3.0}, {3.4, 3.0}, false});
  rig.Sense(false);
  // Seen through on the beams' axes: gone. Each beam's off-axis points stay (the wall could have
  // been at the cone's edge and only slipped out of it) until they are kKeepS old.
  int off_axis = 0;
  for (const ObstacleMemory::Point& p : rig.model.obstacles().points()) {
    if (p.at.x() > 3.0) continue;
    EXPECT_GT(std::abs(p.at.y()), 0.05) << "a point at " << p.at.transpose() << " was kept";
    ++off_axis;
  }
  EXPECT_GT(off_axis, 0);
  rig.Run([](const DriveContext&) { return RoutineStep{{}, RoutineStatus::kRunning}; },
          ObstacleMemory::kKeepS + 0.5);
  for (const ObstacleMemory::Point& p : rig.model.obstacles().points()) {
    EXPECT_GT(p.at.x(), 3.0) << "a point at " << p.at.transpose() << " was kept";
  }
}

// A wall end at the edge of a front-right cone (mount 10, axis -30 deg): its echo is remembered
// on the axis and 0.6 of the half-width either side; the robot moves, the end slips out of the
// cone and the beam reads the far wall. The point placed toward the end must stay.
TEST(ObstacleMemory, KeepsAWallEndThatSlippedOutOfTheConesEdge) {
  const robot::SonarLayout layout = AtrvJrConfig().sonar;
  ObstacleMemory memory(layout);
  const robot::SonarMount& m = layout.mounts[10];
  const double edge = m.yaw_rad - 0.95 * 0.5 * layout.beam_width_rad;
  const Eigen::Vector2d end =
      Eigen::Vector2d(m.x_m, m.y_m) + 0.25 * Eigen::Vector2d(std::cos(edge), std::sin(edge));
  robot::SonarRing ring;
  ring.fill(std::numeric_limits<double>::infinity());
  ring[10] = 0.25;
  memory.Update(ring, Pose2D{0, 0, 0}, 0.0, 0);
  ring[10] = 4.5;
  memory.Update(ring, Pose2D{0, 0, 0}, 0.0, 100'000'000);
  double nearest = 1e9;
  for (const ObstacleMemory::Point& p : memory.points()) {
    nearest = std::min(nearest, (p.at - end).norm());
  }
  EXPECT_LT(nearest, 0.03);
}

}  // namespace
}  // namespace overwatch::behavior
