// The cover choice's trace (cover_choice_trace.hpp): every wall weighed, with its verdict.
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

TEST(CoverChoiceTrace, OwnGoalChosenTeamNotConsidered) {
  const std::vector<WallSegment> own = {{{4.2, 2.7}, {3.0, 2.7}}, {{1.0, 2.0}, {0.2, 2.0}}};
  const std::vector<map::CoverSegment> team = {Sighted({5.2, 5.3}, {6.4, 5.3}, {"r5", "r6"}, 2.0)};
  CoverChoiceTrace trace;
  const auto goal = ChooseCoverWithTeam(own, team, kSelf, kEndpoint, {}, {}, &trace);
  ASSERT_TRUE(goal);
  EXPECT_TRUE(ChooseCoverWithTeam(own, team, kSelf, kEndpoint, {}, {}));
  ASSERT_EQ(trace.walls.size(), 3u);
  ASSERT_EQ(trace.chosen, std::size_t{0});
  EXPECT_EQ(trace.walls[0].verdict, CoverVerdict::kChosen);
  EXPECT_EQ(trace.walls[1].verdict, CoverVerdict::kLittleProgress);
  EXPECT_EQ(trace.walls[2].source, CoverSource::kTeam);
  EXPECT_EQ(trace.walls[2].verdict, CoverVerdict::kNotConsidered);
  EXPECT_EQ(trace.walls[2].robots, 2u);
  EXPECT_TRUE(trace.walls[2].confirmed);
  ASSERT_TRUE(trace.goal);
  EXPECT_NEAR((*trace.goal - goal->goal).norm(), 0.0, 1e-12);
}

// No own cover: the team's confirmed segment is blocked by an unconfirmed one, and the trace
// names the blocker by its index.
TEST(CoverChoiceTrace, NamesTheSegmentThatBlocksThePath) {
  const std::vector<map::CoverSegment> team = {Sighted({5.2, 4.4}, {6.4, 4.4}, {"r5", "r6"}, 2.0),
                                               Sighted({3.0, 3.0}, {3.0, 5.0}, {"r6"}, 7.0)};
  const Eigen::Vector2d self(1.0, 4.0);
  CoverChoiceTrace trace;
  EXPECT_FALSE(ChooseCoverWithTeam({}, team, self, kEndpoint, {{0.0, 0.0}}, {}, &trace));
  ASSERT_EQ(trace.walls.size(), 2u);
  EXPECT_FALSE(trace.chosen);
  EXPECT_EQ(trace.walls[0].verdict, CoverVerdict::kPathBlocked);
  EXPECT_EQ(trace.walls[0].blocked_by, std::size_t{1});
  EXPECT_EQ(trace.walls[1].verdict, CoverVerdict::kUnconfirmed);
  const std::string json = ToJson(trace);
  EXPECT_EQ(json.find('\n'), std::string::npos);
  EXPECT_NE(json.find("\"chosen\":null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"verdict\":\"PATH_BLOCKED\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"blocked_by\":1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"teammates\":[[0,0]]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"self\":[1,4]"), std::string::npos) << json;
}

TEST(CoverChoiceTrace, ChooseCoverAloneTracesTheScanOnly) {
  CoverChoiceTrace trace;
  trace.walls.resize(5);  // reset by the choice
  const auto goal =
      ChooseCover({{{4.2, 2.7}, {3.0, 2.7}}}, kSelf, kEndpoint, {{3.7, 3.4}}, {}, &trace);
  EXPECT_FALSE(goal);
  ASSERT_EQ(trace.walls.size(), 1u);
  EXPECT_EQ(trace.walls[0].verdict, CoverVerdict::kCrowded);
  EXPECT_NE(ToJson(trace).find("\"src\":\"own\""), std::string::npos);
}

}  // namespace
}  // namespace overwatch::behavior
