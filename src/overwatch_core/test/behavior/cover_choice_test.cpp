#include "overwatch/core/behavior/cover_choice.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace overwatch::behavior {
namespace {

const Eigen::Vector2d kBeacon(12.0, 4.0);

CoverChoiceOptions Options() { return CoverChoiceOptions{}; }

TEST(CoverChoice, GoalBesideAWallAlongThePath) {
  // Wall below the direct line; the robot is above it: goal on the robot's side, inset from the
  // end nearer the endpoint.
  const WallSegment wall{{4.2, 2.7}, {3.0, 2.7}};
  const auto goal = GoalBeside(wall, {1.3, 3.2}, kBeacon, Options());
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 3.7, 1e-9);
  EXPECT_NEAR(goal->goal.y(), 3.3, 1e-9);
  EXPECT_FALSE(goal->hidden);
  EXPECT_NEAR(goal->face_heading_rad, 0.0, 1e-9);  // along the wall toward its near end
  EXPECT_FALSE(goal->wall_on_left);                // wall below: on the right
}

TEST(CoverChoice, WallAcrossThePathGivesAHiddenSpot) {
  const WallSegment wall{{6.0, 4.6}, {6.0, 2.6}};
  const auto goal = GoalBeside(wall, {1.0, 4.0}, kBeacon, Options());
  ASSERT_TRUE(goal);
  EXPECT_TRUE(goal->hidden);
  EXPECT_NEAR(goal->goal.x(), 5.4, 1e-9);
  EXPECT_TRUE(SegmentsCross(goal->goal, kBeacon, wall.near, wall.far));
}

TEST(CoverChoice, MostProgressWithinTheBoundLimit) {
  const std::vector<WallSegment> walls = {
      {{4.2, 2.7}, {3.0, 2.7}},  // 2.4 m away
      {{6.4, 5.3}, {5.2, 5.3}},  // about 5 m
      {{8.6, 2.7}, {7.4, 2.7}},  // too far for one bound
  };
  const auto goal = ChooseCover(walls, {1.3, 3.2}, kBeacon, {}, Options());
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 5.9, 1e-9);
  EXPECT_NEAR(goal->goal.y(), 4.7, 1e-9);
}

TEST(CoverChoice, NotWhereTheCompanionIs) {
  const std::vector<WallSegment> walls = {{{4.2, 2.7}, {3.0, 2.7}}, {{6.4, 5.3}, {5.2, 5.3}}};
  const auto goal = ChooseCover(walls, {1.3, 4.8}, kBeacon, {Eigen::Vector2d(5.9, 4.7)}, Options());
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 3.7, 1e-9);
}

TEST(CoverChoice, NothingUsableNearTheEnd) {
  // The wall the robot is at gives no progress; a wall behind it neither.
  const std::vector<WallSegment> walls = {{{9.4, 2.7}, {8.2, 2.7}}, {{4.2, 2.7}, {3.0, 2.7}}};
  EXPECT_FALSE(ChooseCover(walls, {9.3, 3.3}, kBeacon, {}, Options()));
  EXPECT_FALSE(ChooseCover({}, {1.0, 1.0}, kBeacon, {}, Options()));
}

TEST(CoverChoice, PathThroughAnotherWallIsNotTaken) {
  const std::vector<WallSegment> walls = {{{6.4, 4.4}, {5.2, 4.4}}, {{3.0, 5.0}, {3.0, 3.0}}};
  const auto goal = ChooseCover(walls, {1.0, 4.0}, kBeacon, {}, Options());
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 2.4, 1e-9);  // the wall in the way is the cover
}

TEST(CoverChoice, SegmentsCross) {
  EXPECT_TRUE(SegmentsCross({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(SegmentsCross({0, 0}, {1, 1}, {2, 0}, {3, 1}));
  EXPECT_FALSE(SegmentsCross({0, 0}, {1, 0}, {0, 1}, {1, 1}));  // parallel
}

// Issue 11: a robot snagged on the end of a wall next to the straight path to its goal. A
// goal whose path passes within the robot's radius + 0.1 m of a seen wall end is not taken.
TEST(ChooseCover, APathThatClipsAWallEndIsNotTaken) {
  const Eigen::Vector2d self(1.3, 3.2);
  const WallSegment target{{4.2, 2.7}, {3.0, 2.7}};      // goal (3.7, 3.3), as above
  const WallSegment clipped{{2.5, 3.55}, {2.5, 4.8}};    // its end 0.3 m beside the path
  const WallSegment clear{{2.5, 4.3}, {2.5, 5.5}};       // its end 1 m beside the path
  CoverChoiceOptions options = Options();
  options.path_clearance_m = 0.5;
  ASSERT_TRUE(ChooseCover({target}, self, kBeacon, {}, options));
  EXPECT_FALSE(ChooseCover({target, clipped}, self, kBeacon, {}, options));
  const auto goal = ChooseCover({target, clear}, self, kBeacon, {}, options);
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->goal.x(), 3.7, 1e-9);
}

}  // namespace
}  // namespace overwatch::behavior
