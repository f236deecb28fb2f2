// Issue 3 section 5 (and issue 12 for the teams: trio, squad): every shipped arena succeeds for
// seeds 1-10, both_moving_s is 0 and max_movers 1, and in
// arenas with cover at least 80% of the intermediate bounds end within 0.8 m of cover.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "mission_run.hpp"

namespace overwatch::testing {
namespace {

class ShippedArena : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(ShippedArena, SucceedsWithTheOverwatchInvariantAndCover) {
  const auto& [file, seed] = GetParam();
  const sim::Arena arena = sim::LoadArena(file);
  const mission::MissionResult r = RunMission(arena, static_cast<std::uint64_t>(seed));
  const std::string why = Describe(r);
  EXPECT_TRUE(r.success) << why;
  EXPECT_EQ(r.both_moving_s, 0.0) << why;
  EXPECT_EQ(r.max_movers, 1) << why;  // the team invariant: one robot moves at a time
  for (const auto& robot : r.robots) EXPECT_EQ(robot.collisions, 0) << robot.name << "\n" << why;
  if (!arena.cover.empty()) {
    EXPECT_GE(r.bounds_total, 1) << "an arena with cover but no bound to cover\n" << why;
    EXPECT_GE(r.bounds_in_cover, 0.8 * r.bounds_total) << why;
  }
}

// Every shipped arena, squad (5 robots) included: its END slots (docs/behavior.md "END slots")
// let the fifth robot park too.
INSTANTIATE_TEST_SUITE_P(
    Seeds1To10, ShippedArena,
    ::testing::Combine(::testing::ValuesIn(ShippedArenaFiles()), ::testing::Range(1, 11)),
    [](const ::testing::TestParamInfo<ShippedArena::ParamType>& info) {
      return ArenaStem(std::get<0>(info.param)) + "_seed" + std::to_string(std::get<1>(info.param));
    });

TEST(ShippedArenas, IncludeLabCorridorOpenTrioAndSquad) {
  std::set<std::string> stems;
  for (const auto& file : ShippedArenaFiles()) stems.insert(ArenaStem(file));
  EXPECT_TRUE(stems.count("lab") && stems.count("corridor") && stems.count("open"));
  EXPECT_TRUE(stems.count("trio") && stems.count("squad"));
}

}  // namespace
}  // namespace overwatch::testing
