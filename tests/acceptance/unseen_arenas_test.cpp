// Issue 3 section 5, "arenas nobody has seen": random valid arenas of the shipped format,
// written to a temp dir and loaded like any arena file, must succeed too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <set>
#include <string>

#include "arena_generator.hpp"
#include "mission_run.hpp"

namespace overwatch::testing {
namespace {

std::string WriteArena(const GeneratedArena& generated) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "overwatch_unseen_arenas";
  std::filesystem::create_directories(dir);
  const auto path = dir / (generated.name + ".yaml");
  std::ofstream(path) << generated.yaml;
  return path.string();
}

TEST(ArenaGenerator, IsDeterministicAndVaries) {
  EXPECT_EQ(RandomArena(3).yaml, RandomArena(3).yaml);
  EXPECT_NE(RandomArena(3).yaml, RandomArena(4).yaml);
}

TEST(ArenaGenerator, PutsTheBeaconOnDifferentWalls) {
  std::set<long> facings;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto arena = sim::ParseArenaText(RandomArena(seed).yaml, "generated.yaml");
    facings.insert(std::lround(arena.endpoint.facing_rad * 2 / 3.14159265358979));
  }
  EXPECT_GE(facings.size(), 3u);
}

class UnseenArena : public ::testing::TestWithParam<int> {};

TEST_P(UnseenArena, Succeeds) {
  const GeneratedArena generated = RandomArena(static_cast<std::uint64_t>(GetParam()));
  const sim::Arena arena = sim::LoadArena(WriteArena(generated));
  const mission::MissionResult r = RunMission(arena, static_cast<std::uint64_t>(GetParam()));
  const std::string why = Describe(r) + generated.yaml;
  EXPECT_TRUE(r.success) << why;
  EXPECT_EQ(r.both_moving_s, 0.0) << why;
}

INSTANTIATE_TEST_SUITE_P(Generated, UnseenArena, ::testing::Range(1, 7));

}  // namespace
}  // namespace overwatch::testing
