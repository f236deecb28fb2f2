#include "overwatch/mission/mission_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace overwatch::mission {
namespace {

using behavior::State;

behavior::Outputs Out(State state, double cmd_mps = 0) {
  behavior::Outputs out;
  out.state = state;
  out.cmd_vel.linear_mps = cmd_mps;
  return out;
}

std::map<std::string, Twist2D> Speeds(double r4, double r5) {
  return {{"r4", Twist2D{r4, 0}}, {"r5", Twist2D{r5, 0}}};
}

MissionMetrics TwoRobots(std::vector<Segment> covers = {}) {
  return MissionMetrics({"r4", "r5"}, std::move(covers), {});
}

TEST(DistanceToSegment, ProjectsOntoTheSegmentOrItsEnds) {
  const Segment s{{0, 0}, {2, 0}};
  EXPECT_DOUBLE_EQ(DistanceToSegment({1, 1}, s), 1.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({3, 0}, s), 1.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({-3, 4}, s), 5.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({1, 1}, Segment{{1, 0}, {1, 0}}), 1.0);
}

TEST(MissionMetrics, BothMovingCountsOnlyWhenBothExceedEpsilonAndNobodyEnded) {
  auto m = TwoRobots();
  m.OnPhysics(0.02, 0.02, Speeds(0.3, 0.0));
  m.OnPhysics(0.04, 0.02, Speeds(0.3, 0.01));  // under the 0.02 m/s epsilon
  EXPECT_DOUBLE_EQ(m.both_moving_s(), 0.0);
  m.OnPhysics(0.06, 0.02, Speeds(0.3, -0.2));  // reversing counts as moving
  m.OnPhysics(0.08, 0.02, Speeds(0.3, 0.2));
  EXPECT_NEAR(m.both_moving_s(), 0.04, 1e-12);
  m.OnBehavior(0.1, "r4", Out(State::kEnd), {});
  m.OnPhysics(0.12, 0.02, Speeds(0.3, 0.2));
  EXPECT_NEAR(m.both_moving_s(), 0.04, 1e-12);
}

// Issue 12: max_movers is the most robots above the moving epsilon at once, before any ended.
TEST(MissionMetrics, MaxMoversCountsEveryRobotMovingAtOnceUntilOneEnds) {
  MissionMetrics m({"r4", "r5", "r6"}, {}, {});
  const auto speeds = [](double a, double b, double c) {
    return std::map<std::string, Twist2D>{
        {"r4", Twist2D{a, 0}}, {"r5", Twist2D{b, 0}}, {"r6", Twist2D{c, 0}}};
  };
  m.OnPhysics(0.02, 0.02, speeds(0.3, 0.0, 0.0));
  EXPECT_EQ(m.max_movers(), 1);
  m.OnPhysics(0.04, 0.02, speeds(0.3, 0.01, -0.2));  // r5 under the epsilon, r6 reversing
  EXPECT_EQ(m.max_movers(), 2);
  m.OnPhysics(0.06, 0.02, speeds(0.3, 0.2, 0.2));
  EXPECT_EQ(m.max_movers(), 3);
  MissionMetrics after_end({"r4", "r5", "r6"}, {}, {});
  after_end.OnPhysics(0.02, 0.02, speeds(0.3, 0.0, 0.0));
  after_end.OnBehavior(0.03, "r4", Out(State::kEnd), {});
  after_end.OnPhysics(0.04, 0.02, speeds(0.3, 0.2, 0.2));  // after an END: not counted
  EXPECT_EQ(after_end.max_movers(), 1);
}

TEST(MissionMetrics, BoundsEndingNearCoverAreInCoverAndTheLastBoundIsNotIntermediate) {
  auto m = TwoRobots({Segment{{3, 1}, {3, 3}}});
  m.OnBehavior(0, "r4", Out(State::kBoundForward), Pose2D{1, 2, 0});
  m.OnBehavior(5, "r4", Out(State::kWatch), Pose2D{2.4, 2, 0});  // 0.6 m from cover
  m.OnBehavior(6, "r4", Out(State::kBoundForward), Pose2D{2.4, 2, 0});
  m.OnBehavior(9, "r4", Out(State::kWatch), Pose2D{5, 2, 0});    // 2 m away
  m.OnBehavior(10, "r4", Out(State::kBoundForward), Pose2D{5, 2, 0});
  m.OnBehavior(15, "r4", Out(State::kEnd), Pose2D{9, 2, 0});
  m.Finish(16);
  EXPECT_EQ(m.robot("r4").bounds, 3);
  EXPECT_EQ(m.bounds_total(), 2);
  EXPECT_EQ(m.bounds_in_cover(), 1);
  EXPECT_NEAR(m.bounds()[0].cover_distance_m, 0.6, 1e-12);
  EXPECT_EQ(m.robot("r4").end_s, 15.0);
  EXPECT_EQ(m.transitions().size(), 6u);
}

TEST(MissionMetrics, AnUnfinishedBoundIsNeitherIntermediateNorFinal) {
  auto m = TwoRobots({Segment{{3, 1}, {3, 3}}});
  m.OnBehavior(0, "r5", Out(State::kBoundForward), Pose2D{1, 2, 0});
  m.OnBehavior(1, "r5", Out(State::kBoundForward), Pose2D{2.5, 2, 0});
  m.Finish(2);
  ASSERT_EQ(m.bounds().size(), 1u);
  EXPECT_EQ(m.bounds()[0].ended_in, State::kBoundForward);
  EXPECT_DOUBLE_EQ(m.bounds()[0].end_pose.x_m, 2.5);
  EXPECT_EQ(m.bounds_total(), 0);
}

TEST(MissionMetrics, DangerResponseTimesTheMoversRiseAboveItsBoundBaseline) {
  auto m = TwoRobots();
  m.OnBehavior(0.0, "r4", Out(State::kBoundForward, 0.3), {});
  m.OnBehavior(0.0, "r5", Out(State::kWatch), {});
  m.OnPhysics(0.02, 0.02, Speeds(0.3, 0));
  m.OnPublish(1.0, protocol::RobotMessage{"r5", "DANGER 45.00", 0, 7});
  m.OnBehavior(1.05, "r4", Out(State::kBoundForward, 0.33), {});  // under the 0.05 margin
  m.OnBehavior(1.25, "r4", Out(State::kBoundForward, 0.5), {});
  m.OnPhysics(1.30, 0.02, Speeds(0.34, 0));
  m.OnPhysics(1.50, 0.02, Speeds(0.36, 0));
  ASSERT_EQ(m.danger_responses().size(), 1u);
  const auto& d = m.danger_responses()[0];
  EXPECT_EQ(d.mover, "r4");
  EXPECT_DOUBLE_EQ(d.baseline_command_mps, 0.3);
  ASSERT_TRUE(d.command_rise_s);
  EXPECT_NEAR(*d.command_rise_s, 0.25, 1e-12);
  ASSERT_TRUE(d.truth_rise_s);
  EXPECT_NEAR(*d.truth_rise_s, 0.5, 1e-12);
}

TEST(MissionMetrics, RepeatedDangerWithinTheWindowIsOneEpisode) {
  auto m = TwoRobots();
  m.OnBehavior(0.0, "r4", Out(State::kBoundForward, 0.3), {});
  m.OnPublish(1.0, protocol::RobotMessage{"r5", "DANGER", 0, 1});
  m.OnPublish(2.0, protocol::RobotMessage{"r5", "DANGER", 0, 2});
  m.OnPublish(20.0, protocol::RobotMessage{"r5", "DANGER", 0, 3});
  m.OnPublish(20.0, protocol::RobotMessage{"r5", "WATCHING 1", 0, 4});
  EXPECT_EQ(m.danger_messages(), 3);
  EXPECT_EQ(m.danger_responses().size(), 2u);
}

TEST(MissionMetrics, NoRiseIsRecordedAfterTheBoundEnds) {
  auto m = TwoRobots();
  m.OnBehavior(0.0, "r4", Out(State::kBoundForward, 0.3), {});
  m.OnPublish(1.0, protocol::RobotMessage{"r5", "DANGER", 0, 1});
  m.OnBehavior(1.5, "r4", Out(State::kWatch, 0.0), {});
  m.OnBehavior(2.0, "r4", Out(State::kBoundForward, 0.5), {});
  ASSERT_EQ(m.danger_responses().size(), 1u);
  EXPECT_FALSE(m.danger_responses()[0].command_rise_s);
}

TEST(MissionMetrics, DangerWithNobodyBoundingHasNoMover) {
  auto m = TwoRobots();
  m.OnPublish(1.0, protocol::RobotMessage{"r5", "DANGER", 0, 1});
  ASSERT_EQ(m.danger_responses().size(), 1u);
  EXPECT_TRUE(m.danger_responses()[0].mover.empty());
}

TEST(MetricsOptions, ValidateNamesTheField) {
  MetricsOptions bad;
  bad.cover_radius_m = 0;
  try {
    bad.Validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cover_radius_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace overwatch::mission
