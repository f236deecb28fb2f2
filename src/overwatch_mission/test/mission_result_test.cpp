#include "overwatch/mission/mission_result.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace overwatch::mission {
namespace {

using behavior::State;

RobotResult Robot(State final_state, bool reached, int collisions = 0) {
  RobotResult r;
  r.name = "r4";
  r.final_state = final_state;
  r.reached_endpoint = reached;
  r.collisions = collisions;
  r.endpoint_distance_m = 2.345;
  return r;
}

behavior::Outputs ResultOut(State state, double cmd_mps = 0) {
  behavior::Outputs out;
  out.state = state;
  out.cmd_vel.linear_mps = cmd_mps;
  return out;
}

TEST(RobotFailures, NoneForARobotInEndAtTheBeaconWithoutCollisions) {
  EXPECT_TRUE(RobotFailures(Robot(State::kEnd, true), 12.0, 1.5).empty());
}

TEST(RobotFailures, TimedOutQuotesStateTimeAndTheEndNote) {
  const auto f = RobotFailures(Robot(State::kWatch, false), 300.04, 1.5, " (behavior ended: x)");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FailureKind::kTimedOut);
  EXPECT_EQ(f[0].robot, "r4");
  EXPECT_EQ(f[0].detail, "r4 still in " + std::string(to_string(State::kWatch)) +
                             " at 300.0 s (behavior ended: x)");
  EXPECT_EQ(RobotFailures(Robot(State::kWatch, false), 300.04, 1.5)[0].detail,
            "r4 still in " + std::string(to_string(State::kWatch)) + " at 300.0 s");
}

TEST(RobotFailures, NotAtEndpointQuotesDistanceAndRadiusAndIgnoresTheNote) {
  const auto f = RobotFailures(Robot(State::kEnd, false), 12.0, 1.5, " (ignored)");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FailureKind::kNotAtEndpoint);
  EXPECT_EQ(f[0].detail, "r4 ended 2.35 m from the beacon (radius 1.50 m)");
}

TEST(RobotFailures, CollisionsComeAfterTheEndFailure) {
  const auto f = RobotFailures(Robot(State::kWatch, false, 3), 10.0, 1.5);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].kind, FailureKind::kTimedOut);
  EXPECT_EQ(f[1].kind, FailureKind::kCollision);
  EXPECT_EQ(f[1].detail, "r4 collided 3 times");
  EXPECT_EQ(RobotFailures(Robot(State::kEnd, true, 1), 10.0, 1.5).size(), 1u);
}

TEST(CopyMetrics, CopiesEveryMeasureAndLeavesTheRest) {
  MissionMetrics m({"r4", "r5"}, {Segment{{3, 1}, {3, 3}}}, {});
  m.OnBehavior(0, "r4", ResultOut(State::kBoundForward, 0.3), Pose2D{1, 2, 0});
  m.OnBehavior(0, "r5", ResultOut(State::kWatch), Pose2D{1, 1, 0});
  m.OnPhysics(0.5, 0.5, {{"r4", Twist2D{0.3, 0}}, {"r5", Twist2D{0.3, 0}}});
  m.OnPublish(1.0, protocol::RobotMessage{"r5", "DANGER", 0, 1});
  m.OnCollision(2.0, "r4", Pose2D{2, 2, 0});
  m.OnBehavior(5, "r4", ResultOut(State::kWatch), Pose2D{2.4, 2, 0});
  m.OnBehavior(6, "r4", ResultOut(State::kEnd), Pose2D{2.4, 2, 0});
  m.Finish(7);

  MissionResult r;
  r.arena = "kept";
  r.behavior_steps = 42;
  CopyMetrics(m, r);
  EXPECT_DOUBLE_EQ(r.both_moving_s, m.both_moving_s());
  EXPECT_GT(r.both_moving_s, 0.0);
  EXPECT_EQ(r.bounds_in_cover, m.bounds_in_cover());
  EXPECT_EQ(r.bounds_total, m.bounds_total());
  EXPECT_EQ(r.bounds.size(), m.bounds().size());
  EXPECT_EQ(r.bounds.size(), 1u);
  EXPECT_EQ(r.danger_messages, 1);
  EXPECT_EQ(r.danger_events, 1);
  EXPECT_EQ(r.danger_responses.size(), 1u);
  EXPECT_EQ(r.transitions.size(), m.transitions().size());
  EXPECT_FALSE(r.transitions.empty());
  EXPECT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.arena, "kept");
  EXPECT_EQ(r.behavior_steps, 42u);
}

}  // namespace
}  // namespace overwatch::mission
