// ChooseCoverWithTeam (issue 12 §2): the situations in which the team's segments made the
// mover end a bound out of cover, on synthetic segments.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "overwatch/core/behavior/cover_choice.hpp"
#include "cover_test_points.hpp"

namespace overwatch::behavior {
namespace {

using cover_test::kEndpoint;
using cover_test::kSelf;
using cover_test::Sighted;

TEST(CoverConfirmed, TwoRobotsOrOneCloseView) {
  const CoverChoiceOptions options;
  EXPECT_TRUE(Confirmed(Sighted({0, 0}, {1, 0}, {"r4", "r5"}, 7.0), options));
  EXPECT_TRUE(Confirmed(Sighted({0, 0}, {1, 0}, {"r4"}, options.confirm_range_m), options));
  EXPECT_FALSE(Confirmed(Sighted({0, 0}, {1, 0}, {"r4"}, options.confirm_range_m + 0.1), options));
}

// The own scan has a usable wall: a farther team segment with more progress does not replace it
// (as without sharing), even a confirmed one.
TEST(ChooseCoverWithTeam, OwnWallFirst) {
  const std::vector<WallSegment> own = {{{4.2, 2.7}, {3.0, 2.7}}};  // goal (3.7, 3.3)
  const std::vector<map::CoverSegment> team = {
      Sighted({5.2, 5.3}, {6.4, 5.3}, {"r5", "r6"}, 2.0)};  // goal (5.9, 4.7): more progress
  ASSERT_TRUE(ChooseCover({own[0], {{6.4, 5.3}, {5.2, 5.3}}}, kSelf, kEndpoint, {}, {}));
  const auto goal = ChooseCoverWithTeam(own, team, kSelf, kEndpoint, {}, {});
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 3.7, 1e-9);
  EXPECT_NEAR(goal->goal.y(), 3.3, 1e-9);
}

// The team's copy of the own wall, 0.2 m nearer the robot (a far view's range bias or the
// sender's drift), lies within the path clearance of the own goal: mixed into one list it
// rejects the own wall's goal; kept apart it must not.
TEST(ChooseCoverWithTeam, ABiasedCopyOfTheOwnWallDoesNotBlockIt) {
  const std::vector<WallSegment> own = {{{4.2, 2.7}, {3.0, 2.7}}};
  const std::vector<map::CoverSegment> team = {Sighted({3.0, 2.9}, {4.2, 2.9}, {"r5"}, 5.0)};
  const std::vector<WallSegment> mixed = {own[0], {{4.2, 2.9}, {3.0, 2.9}}};
  const auto mixed_goal = ChooseCover(mixed, kSelf, kEndpoint, {}, {});
  EXPECT_TRUE(!mixed_goal || mixed_goal->wall.near.y() > 2.8) << "the copy blocks the own goal";
  const auto goal = ChooseCoverWithTeam(own, team, kSelf, kEndpoint, {}, {});
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 3.7, 1e-9);
  EXPECT_NEAR(goal->wall.near.y(), 2.7, 1e-9) << "the own wall, not the copy";
}

// No own cover: a segment one teammate saw once from far away is not a goal; seen by two
// robots, or once from near, it is.
TEST(ChooseCoverWithTeam, OnlyConfirmedTeamSegmentsAreGoals) {
  const CoverChoiceOptions options;
  const Eigen::Vector2d a(5.2, 5.3), b(6.4, 5.3);
  EXPECT_FALSE(ChooseCoverWithTeam({}, {Sighted(a, b, {"r5"}, 6.0)}, kSelf, kEndpoint, {}, options));
  const auto two = ChooseCoverWithTeam({}, {Sighted(a, b, {"r5", "r6"}, 6.0)}, kSelf, kEndpoint, {},
                                       options);
  ASSERT_TRUE(two);
  EXPECT_NEAR(two->goal.x(), 5.9, 1e-9);
  EXPECT_NEAR(two->goal.y(), 4.7, 1e-9);
  EXPECT_TRUE(ChooseCoverWithTeam({}, {Sighted(a, b, {"r5"}, 3.0)}, kSelf, kEndpoint, {}, options));
}

// The own scan saw a wall and rejected it (a teammate is there); the team's slightly shifted
// copy of the same wall is not taken instead.
TEST(ChooseCoverWithTeam, AWallTheOwnScanRejectedIsNotTakenFromTheTeam) {
  const std::vector<WallSegment> own = {{{6.4, 5.3}, {5.2, 5.3}}};
  const std::vector<Eigen::Vector2d> mates = {{5.9, 4.7}};
  const std::vector<map::CoverSegment> team = {Sighted({5.3, 5.2}, {6.6, 5.25}, {"r5", "r6"}, 2.0)};
  EXPECT_FALSE(ChooseCover(own, kSelf, kEndpoint, mates, {}));
  EXPECT_FALSE(ChooseCoverWithTeam(own, team, kSelf, kEndpoint, mates, {}));
}

// An unconfirmed segment is no goal but still a wall in the way of the path.
TEST(ChooseCoverWithTeam, UnconfirmedSegmentsStillBlockThePath) {
  const map::CoverSegment target = Sighted({5.2, 4.4}, {6.4, 4.4}, {"r5", "r6"}, 2.0);
  const map::CoverSegment across = Sighted({3.0, 3.0}, {3.0, 5.0}, {"r6"}, 7.0);
  const Eigen::Vector2d self(1.0, 4.0);
  ASSERT_TRUE(ChooseCoverWithTeam({}, {target}, self, kEndpoint, {}, {}));
  EXPECT_FALSE(ChooseCoverWithTeam({}, {target, across}, self, kEndpoint, {}, {}));
}

// Over DDS (trio seed 8, r6 at t = 103 s, from its cover_choice trace): the own scan's goals are
// all crowded by teammates, and the team's one confirmed new segment, (10.24, 6.29)-(9.07, 6.25)
// seen by two robots with sigma 0.015 m, is the fourth wall (truth y = 5.8) 0.45 m off in r6's
// frame: the senders' drift. Its goal, 0.6 m from the copy, lay 0.15 m from the real wall; the
// bound ended after 0.5 m, out of cover. The same scan shows the drift: the team's copy of the
// third wall is 0.3-0.36 m off r6's own view of it. So no team goal; with copies that agree with
// the own walls, the same segment is the goal.
TEST(ChooseCoverWithTeam, NoTeamGoalWhenTheTeamsCopiesOfOwnWallsDisagree) {
  const Eigen::Vector2d self(4.466, 5.105);
  const Eigen::Vector2d endpoint(13.576, 4.538);
  const std::vector<Eigen::Vector2d> mates = {{5.82, 4.775}, {7.879, 3.62}};
  const std::vector<WallSegment> own = {{{6.39, 5.941}, {5.336, 5.891}},
                                        {{8.526, 3.428}, {7.329, 3.384}}};
  const map::CoverSegment far_wall = Sighted({10.237, 6.288}, {9.071, 6.249}, {"r4", "r5"}, 2.945);
  const map::CoverSegment second = Sighted({6.335, 5.843}, {5.26, 5.823}, {"r4", "r5", "r6"}, 0.93);
  const map::CoverSegment third_off = Sighted({8.352, 3.148}, {7.177, 3.023}, {"r4", "r5", "r6"}, 2.2);
  const map::CoverSegment third_ok = Sighted({8.5, 3.41}, {7.3, 3.39}, {"r4", "r5", "r6"}, 2.2);
  const CoverChoiceOptions options;
  ASSERT_FALSE(ChooseCover(own, self, endpoint, mates, options)) << "the own goals are crowded";

  CoverChoiceTrace trace;
  EXPECT_FALSE(ChooseCoverWithTeam(own, {third_off, far_wall, second}, self, endpoint, mates,
                                   options, &trace));
  ASSERT_TRUE(trace.team_frame_disagreement_m);
  EXPECT_GT(*trace.team_frame_disagreement_m, 0.3);
  EXPECT_LT(*trace.team_frame_disagreement_m, 0.4);
  EXPECT_EQ(trace.walls[3].verdict, CoverVerdict::kFrameMismatch);

  const auto goal = ChooseCoverWithTeam(own, {third_ok, far_wall, second}, self, endpoint, mates,
                                        options);
  ASSERT_TRUE(goal) << "copies that agree: the team's segment is usable";
  EXPECT_NEAR(goal->wall.near.x(), 10.237, 1e-9);
}

TEST(TeamFrameDisagreement, LargestOffOfACopyFromItsBestOwnWall) {
  const CoverChoiceOptions options;
  const std::vector<WallSegment> own = {{{0, 0}, {2, 0}}, {{0, 0.1}, {2, 0.1}}, {{5, 5}, {5, 7}}};
  EXPECT_FALSE(TeamFrameDisagreement(own, {{{9, 9}, {10, 9}}}, options)) << "no common wall";
  const auto d = TeamFrameDisagreement(own, {{{0, 0.2}, {2, 0.15}}, {{5.1, 5}, {5.05, 7}}}, options);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 0.1, 1e-9);  // the first copy is 0.1 from the second own wall, at worst
  EXPECT_FALSE(TeamFrameDisagreement({}, {{{0, 0}, {1, 0}}}, options));
}

TEST(SameWall, BothEndsNearTheOther) {
  const WallSegment wall{{0, 0}, {2, 0}};
  EXPECT_TRUE(SameWall({{0.2, 0.3}, {1.8, -0.3}}, wall, 0.5));
  EXPECT_FALSE(SameWall({{0.2, 0.3}, {3.0, 0.0}}, wall, 0.5));
  EXPECT_FALSE(SameWall({{0.0, 0.6}, {2.0, 0.6}}, wall, 0.5));
}

}  // namespace
}  // namespace overwatch::behavior
