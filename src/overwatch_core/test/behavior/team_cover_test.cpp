#include "overwatch/core/behavior/team_cover.hpp"

#include <gtest/gtest.h>

#include "overwatch/core/behavior/cover_choice.hpp"

namespace overwatch::behavior {
namespace {

BehaviorOptions Options(bool share) {
  BehaviorOptions options;
  options.robot_name = "r1";
  options.teammates = {"r2"};
  options.share_cover = share;
  return options;
}

CoverPiece Piece(Eigen::Vector2d near_end, Eigen::Vector2d far_end) {
  CoverPiece p;
  p.near_end = near_end;
  p.far_end = far_end;
  p.far_end_cut = true;
  return p;
}

FrameRecord FrameAt(Eigen::Vector2d camera, std::int64_t stamp_ns) {
  FrameRecord frame;
  frame.pose.position = camera;
  frame.stamp_ns = stamp_ns;
  return frame;
}

TEST(TeamCover, SightingKeepsTheEndsAndTakesTheRangeToTheNearestPoint) {
  const map::CoverSighting s = ToSighting(Piece({3, 1}, {3, -1}), FrameAt({0, 0}, 5).pose, "r1", 5);
  EXPECT_EQ(s.robot, "r1");
  EXPECT_EQ(s.stamp_ns, 5);
  EXPECT_EQ(s.a, Eigen::Vector2d(3, 1));
  EXPECT_FALSE(s.a_cut);
  EXPECT_TRUE(s.b_cut);
  EXPECT_NEAR(s.range_m, 3.0, 1e-12);  // perpendicular foot, not an end
}

TEST(TeamCover, OwnPiecesAreFusedAndSentOnceAndTeammatesAreFused) {
  TeamCover team(Options(true));
  ASSERT_TRUE(team.enabled());
  team.Own({Piece({3, 1}, {3, -1})}, FrameAt({0, 0}, 7));
  team.Receive({{"r2", 8, {6, 0}, {8, 0}, false, false, 3.0}});
  EXPECT_EQ(team.segments().size(), 2u);
  const auto out = team.TakeOutbox();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].robot, "r1");
  EXPECT_TRUE(team.TakeOutbox().empty());
}

TEST(TeamCover, OffSendsNothingAndIgnoresTeammates) {
  TeamCover team(Options(false));
  team.Own({Piece({3, 1}, {3, -1})}, FrameAt({0, 0}, 7));
  team.Receive({{"r2", 8, {6, 0}, {8, 0}, false, false, 3.0}});
  EXPECT_TRUE(team.segments().empty());
  EXPECT_TRUE(team.TakeOutbox().empty());
}

TEST(TeamCover, TeamWallsPutTheEndNearerTheEndpointFirst) {
  map::CoverSegment s;
  s.a = {5, 2};
  s.b = {5, -2};
  const auto walls = TeamWalls({s}, {10, -3});
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].near, Eigen::Vector2d(5, -2));
  EXPECT_EQ(walls[0].far, Eigen::Vector2d(5, 2));
}

TEST(TeamCover, ATeammatesSegmentBeyondTheScanIsChosenAsCoverAhead) {
  // The mover at the origin saw nothing; a watcher saw a wall across the way 4 m ahead.
  map::CoverSegment seen_by_mate;
  seen_by_mate.a = {4, -0.5};
  seen_by_mate.b = {4, 1.5};
  const Eigen::Vector2d endpoint(10, 0);
  const CoverChoiceOptions options;
  EXPECT_FALSE(ChooseCover({}, {0, 0}, endpoint, {}, options));
  const auto goal = ChooseCover(TeamWalls({seen_by_mate}, endpoint), {0, 0}, endpoint, {}, options);
  ASSERT_TRUE(goal);
  EXPECT_LT(goal->goal.x(), 4.0);  // on the mover's side of the wall
  EXPECT_GT(goal->progress_m, options.min_progress_m);
}

}  // namespace
}  // namespace overwatch::behavior
