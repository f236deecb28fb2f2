// Issue 11: snagging on wall ends and getting stuck. GuardPath keeps a straight drive off what
// the sonar shows in the swept corridor; StuckMonitor and BackOff are the recovery.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "overwatch/core/behavior/bound_forward.hpp"
#include "overwatch/core/behavior/motion.hpp"
#include "overwatch/core/behavior/recovery.hpp"
#include "routine_rig.hpp"

namespace overwatch::behavior {
namespace {

using testing::RoutineRig;
using testing::TestBeacon;
using testing::TestScene;
using testing::TestWall;

// Drives toward goal with SteerToward until within 0.2 m of it.
RoutineStatus DriveTo(RoutineRig& rig, const Eigen::Vector2d& goal, double limit_s) {
  return rig.Run(
      [&](const DriveContext& c) {
        if (c.world.DistanceTo(goal) < 0.2) return RoutineStep{{}, RoutineStatus::kDone};
        return RoutineStep{SteerToward(c.world.BearingBody(goal), c.cruise_mps, c),
                           RoutineStatus::kRunning};
      },
      limit_s);
}

// The end of a wall across the way pokes 0.1 m into the robot's 0.4 m collision circle's
// path: straight on, the robot would clip it (centre 0.3 m from the end). It stops short
// instead, on a corner beam that ahead_m() does not look at (StuckMonitor takes it from there).
TEST(GuardPath, StopsShortOfAWallEndInsteadOfSnaggingOnIt) {
  TestScene scene;
  scene.walls.push_back({{3.0, 0.3}, {3.0, 3.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  DriveTo(rig, {6.0, 0.0}, 40);
  EXPECT_GT(rig.min_clearance_m, 0.42);
  EXPECT_GT(rig.world.pose().x_m, 2.0);  // it did drive up to the end
}

TEST(GuardPath, StopsShortOfAWallSquareAhead) {
  TestScene scene;
  scene.walls.push_back({{2.0, -2.0}, {2.0, 2.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  EXPECT_EQ(DriveTo(rig, {4.0, 0.0}, 20), RoutineStatus::kRunning);  // never gets there
  EXPECT_GT(rig.min_clearance_m, 0.42);
  EXPECT_LT(2.0 - rig.world.pose().x_m, 0.7);  // but it came close: 0.15 m front gap + 0.4 overhang
}

TEST(StuckMonitor, FiresAfterTheWindowWithoutProgressOnly) {
  TestScene scene;
  scene.walls.push_back({{1.2, -2.0}, {1.2, 2.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  StuckMonitor monitor;
  monitor.Reset(rig.model);
  double stuck_at_s = -1;
  rig.Run(
      [&](const DriveContext& c) {
        if (monitor.Update(c.world)) {
          stuck_at_s = c.world.now_ns() * 1e-9;
          return RoutineStep{{}, RoutineStatus::kDone};
        }
        return RoutineStep{SteerToward(0.0, c.cruise_mps, c), RoutineStatus::kRunning};
      },
      30);
  EXPECT_GE(stuck_at_s, StuckMonitor::kWindowS);
  EXPECT_LT(stuck_at_s, StuckMonitor::kWindowS + 3.0);
}

TEST(StuckMonitor, DrivingInTheOpenIsNeverStuck) {
  RoutineRig rig(TestScene{}, Pose2D{0, 0, 0});
  StuckMonitor monitor;
  monitor.Reset(rig.model);
  const RoutineStatus status = rig.Run(
      [&](const DriveContext& c) {
        if (monitor.Update(c.world)) return RoutineStep{{}, RoutineStatus::kFailed};
        return RoutineStep{SteerToward(0.0, c.cruise_mps, c), RoutineStatus::kRunning};
      },
      30);
  EXPECT_EQ(status, RoutineStatus::kRunning);
}

// Pinned in front of a wall end on its left: back off, then turn right, away from it.
TEST(BackOff, ReversesThenTurnsAwayFromTheBlock) {
  TestScene scene;
  scene.walls.push_back({{0.75, 0.2}, {0.75, 3.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  BackOff back_off;
  back_off.Start(rig.model, PathCorridorM(rig.options));
  ASSERT_EQ(rig.Run([&](const DriveContext& c) { return back_off.Step(c); }, 20),
            RoutineStatus::kDone);
  EXPECT_NEAR(rig.world.pose().x_m, -BackOff::kReverseM, 0.1);
  EXPECT_NEAR(rig.world.pose().yaw_rad, -BackOff::kTurnRad, 0.1);
}

// Backs off from the origin among `walls`; the closest the body came to them (-1: not done).
double BackOffClearance(const std::vector<TestWall>& walls) {
  TestScene scene;
  scene.walls = walls;
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  BackOff back_off;
  back_off.Start(rig.model, PathCorridorM(rig.options));
  if (rig.Run([&](const DriveContext& c) { return back_off.Step(c); }, 20) !=
      RoutineStatus::kDone) {
    return -1;
  }
  return rig.min_clearance_m;
}

TEST(BackOff, DoesNotReverseIntoAWallBehind) {
  EXPECT_GT(BackOffClearance({{{-0.85, -2.0}, {-0.85, 2.0}, false}}), 0.42);
}

// Trio seed 2: the end of a wall lies behind the robot's back left corner, 0.3 m beside its
// centre line: backing straight 0.5 m would clip it with the body, yet the rear sector's
// minimum stays above the clearance (the wall runs away from the rear beams). It does not
// reverse into it (fails without FreeBehind: clearance 0.30 m).
TEST(BackOff, DoesNotBackIntoAWallEndBesideItsBackCorner) {
  EXPECT_GT(BackOffClearance({{{-0.55, 0.3}, {-0.55, 3.0}, false}}), 0.40);
}

// medium_2026_019 and _161: a solo bound set up in a corner by the beacon's wall. MoveIntoOpen
// wants to drive to the open clearance, the safety layer holds the robot where it is, and
// StuckMonitor fires; the back-off cannot move it either. The set-up then goes on with
// orienting: starting MoveIntoOpen again from the same place looped until 900 s.
TEST(BoundRecovery, AfterBeingStuckGettingIntoTheOpenTheSetUpOrients) {
  TestScene scene;
  scene.walls.push_back({{8.05, -4.0}, {8.05, 4.0}, false});
  scene.walls.push_back({{-1.0, 0.55}, {3.0, 0.55}, false});  // 0.55 m to the left: not open
  scene.beacon = TestBeacon{{8.0, 0.0}, M_PI, 0.6, 0.5};
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  ASSERT_TRUE(rig.model.endpoint());
  BoundForward bound(rig.options);
  BoundRequest request;
  request.solo = true;
  bound.Start(request, rig.model);
  std::vector<BoundPhase> phases{bound.phase()};
  for (int tick = 0; tick < 40 * 20 && phases.size() < 4; ++tick) {
    (void)bound.Step(rig.Context());
    rig.world.Apply(Outputs{}, 0.05);  // pinned: no command moves the robot
    rig.Sense(tick % 2 == 1);
    if (bound.phase() != phases.back()) phases.push_back(bound.phase());
  }
  ASSERT_GE(phases.size(), 3u);
  EXPECT_EQ(phases[0], BoundPhase::kIntoOpen);
  EXPECT_EQ(phases[1], BoundPhase::kRecover);
  EXPECT_EQ(phases[2], BoundPhase::kOrient);
}

// medium_31337_003 and _064: a robot that had never sighted the beacon drove to its teammate's
// estimate (ENDPOINT) and declared END 4.95 m and 7.41 m from the beacon. Arriving on a borrowed
// estimate searches there instead; only an own sighting lets the approach end.
TEST(BoundOnBorrowedEstimate, ArrivingWithoutAnOwnSightingSearchesThenEndsOnOne) {
  TestScene scene;
  scene.walls.push_back({{8.05, -4.0}, {8.05, 4.0}, false});
  RoutineRig rig(scene, Pose2D{0, 0, 0});
  ASSERT_FALSE(rig.model.endpoint());
  ASSERT_TRUE(rig.model.OfferTeammateEndpoint({8.0, 0.0}));
  BoundForward bound(rig.options);
  BoundRequest request;
  request.solo = true;
  bound.Start(request, rig.model);
  BoundOutcome outcome = BoundOutcome::kRunning;
  int tick = 0;
  for (; tick < 120 * 20 && bound.phase() != BoundPhase::kSearch; ++tick) {
    const BoundStep step = bound.Step(rig.Context());
    outcome = step.outcome;
    Outputs out;
    out.cmd_vel = step.cmd;
    rig.world.Apply(out, 0.05);
    rig.Sense(tick % 2 == 1);
    ASSERT_EQ(outcome, BoundOutcome::kRunning) << "t=" << tick * 0.05;
  }
  ASSERT_EQ(bound.phase(), BoundPhase::kSearch);
  EXPECT_GT(rig.world.pose().x_m, 5.5);  // it did drive to the borrowed estimate first
  // The beacon comes into view (it was there all along in the arena; here it appears).
  rig.world.scene().beacon = TestBeacon{{8.0, 0.0}, M_PI, 0.6, 0.5};
  for (; tick < 240 * 20 && outcome == BoundOutcome::kRunning; ++tick) {
    const BoundStep step = bound.Step(rig.Context());
    outcome = step.outcome;
    Outputs out;
    out.cmd_vel = step.cmd;
    out.pan_cmd_rad = step.pan_rad;
    rig.world.Apply(out, 0.05);
    rig.Sense(tick % 2 == 1);
  }
  EXPECT_EQ(outcome, BoundOutcome::kReachedEndpoint);
  EXPECT_GT(rig.model.endpoint_sightings(), 0);
  EXPECT_LT((rig.world.pose().position() - Eigen::Vector2d(8.0, 0.0)).norm(), 1.5);
}

}  // namespace
}  // namespace overwatch::behavior
