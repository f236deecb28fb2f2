// The generator's promises (issue 11 section 1): deterministic, valid, solvable, varied, and
// each difficulty what it says.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "overwatch/arena/arena_generator.hpp"
#include "overwatch/arena/corridor_check.hpp"
#include "../src/layout.hpp"

namespace overwatch::arena {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ArenaGenerator, SameSeedSameArenasOtherSeedOthers) {
  EXPECT_EQ(GenerateArena(7, 3, Difficulty::kMedium).yaml, GenerateArena(7, 3, Difficulty::kMedium).yaml);
  EXPECT_NE(GenerateArena(7, 3, Difficulty::kMedium).yaml, GenerateArena(8, 3, Difficulty::kMedium).yaml);
  EXPECT_NE(GenerateArena(7, 3, Difficulty::kMedium).yaml, GenerateArena(7, 4, Difficulty::kMedium).yaml);
  EXPECT_EQ(GenerateArena(7, 3, Difficulty::kHard).name, "hard_7_003");
}

TEST(ArenaGenerator, EveryArenaIsValidAndSolvable) {
  for (const Difficulty d : {Difficulty::kEasy, Difficulty::kMedium, Difficulty::kHard}) {
    for (const auto& g : GenerateArenas(11, 30, d)) {
      EXPECT_NO_THROW(sim::ValidateArena(g.arena)) << g.yaml;
      EXPECT_TRUE(CorridorCheck(g.arena).solvable) << g.yaml;
      EXPECT_GE(std::min(g.arena.size.x(), g.arena.size.y()), 6.0 - 1e-9) << g.name;
      EXPECT_LE(std::max(g.arena.size.x(), g.arena.size.y()), 25.0 + 1e-9) << g.name;
      EXPECT_LE(g.arena.cover.size(), 8u) << g.name;
      EXPECT_LE(g.arena.intruders.size(), 2u) << g.name;
    }
  }
}

TEST(ArenaGenerator, VariesBeaconWallCoverCountAndOrientation) {
  std::set<long> facings;
  std::set<std::size_t> cover_counts;
  std::set<long> cover_angles;  // 15-degree bins of the segment direction
  for (const auto& g : GenerateArenas(5, 40, Difficulty::kMedium)) {
    facings.insert(std::lround(g.arena.endpoint.facing_rad * 2 / kPi) & 3);
    cover_counts.insert(g.arena.cover.size());
    for (const auto& s : g.arena.cover) {
      const double a = std::atan2(s.b.y() - s.a.y(), s.b.x() - s.a.x());
      cover_angles.insert(std::lround(std::fmod(a + 2 * kPi, kPi) / (kPi / 12)) % 12);
    }
  }
  EXPECT_EQ(facings.size(), 4u);
  EXPECT_GE(cover_counts.size(), 4u);
  EXPECT_GE(cover_angles.size(), 10u);
}

// Position along the line from the robots' starts to the beacon.
double Along(const sim::Arena& a, const Eigen::Vector2d& p) {
  const Eigen::Vector2d s = 0.5 * (a.robots[0].pose.position() + a.robots[1].pose.position());
  return (p - s).dot((a.endpoint.at - s).normalized());
}

TEST(ArenaGenerator, MediumHasCoverEveryFiveMetresObstaclesAndOneIntruder) {
  for (const auto& g : GenerateArenas(21, 40, Difficulty::kMedium)) {
    std::vector<double> along{0.0};
    for (const auto& c : g.arena.cover) along.push_back(Along(g.arena, 0.5 * (c.a + c.b)));
    std::sort(along.begin(), along.end());
    for (std::size_t i = 1; i < along.size(); ++i) EXPECT_LE(along[i] - along[i - 1], 5.0) << g.yaml;
    EXPECT_GE(g.arena.obstacles.size(), 1u) << g.name;
    EXPECT_EQ(g.arena.intruders.size(), 1u) << g.name;
  }
}

TEST(ArenaGenerator, HardHasPassagesCrossCoverAndTwoIntruders) {
  int across = 0;
  int covers = 0;
  for (const auto& g : GenerateArenas(3, 20, Difficulty::kHard)) {
    EXPECT_EQ(g.arena.intruders.size(), 2u) << g.name;
    EXPECT_GE(g.arena.obstacles.size(), 4u) << g.name;  // partition halves + clutter
    const Eigen::Vector2d u = (g.arena.endpoint.at - g.arena.robots[0].pose.position()).normalized();
    for (const auto& c : g.arena.cover) {
      ++covers;
      if (std::abs((c.b - c.a).normalized().dot(u)) < 0.45) ++across;
    }
  }
  EXPECT_GT(across, covers / 2);
}

TEST(ArenaGenerator, EasyIsOpen) {
  for (const auto& g : GenerateArenas(9, 30, Difficulty::kEasy)) {
    EXPECT_LE(g.arena.cover.size(), 3u);
    EXPECT_LE(g.arena.obstacles.size(), 1u);
    EXPECT_TRUE(g.arena.intruders.empty());
  }
}

TEST(ArenaGenerator, YamlReadsBackToTheSameArena) {
  const auto g = GenerateArena(2, 0, Difficulty::kHard);
  const auto again = sim::ParseArenaText(ToYaml(g.arena), "again.yaml");
  EXPECT_EQ(ToYaml(again), g.yaml);
}

TEST(Difficulty, ParsesItsNamesOnly) {
  EXPECT_EQ(ParseDifficulty("hard"), Difficulty::kHard);
  EXPECT_EQ(ParseDifficulty("easy"), Difficulty::kEasy);
  EXPECT_FALSE(ParseDifficulty("Hard"));
  EXPECT_FALSE(ParseDifficulty(""));
}

TEST(ArenaGenerator, TeamsOfThreeToFiveAreValidSolvableTeamArenas) {
  for (const int n : {3, 4, 5}) {
    for (const Difficulty d : {Difficulty::kEasy, Difficulty::kMedium, Difficulty::kHard}) {
      for (const auto& g : GenerateArenas(13, 20, d, n)) {
        ASSERT_EQ(g.arena.robots.size(), static_cast<std::size_t>(n)) << g.name;
        EXPECT_NO_THROW(sim::ValidateTeam(g.arena)) << g.yaml;
        EXPECT_TRUE(CorridorCheck(g.arena).solvable) << g.yaml;
        EXPECT_EQ(g.name.substr(g.name.size() - 3), "_n" + std::to_string(n)) << g.name;
        const char* names[] = {"r4", "r5", "r6", "r7", "r8"};
        for (int k = 0; k < n; ++k) EXPECT_EQ(g.arena.robots[k].name, names[k]) << g.name;
      }
    }
  }
}

TEST(ArenaGenerator, PairArenasDoNotDependOnTheTeamCode) {
  // robots = 2 is the default, and the sets named in docs/behavior.md keep their bytes.
  EXPECT_EQ(GenerateArena(2026, 5, Difficulty::kMedium).yaml,
            GenerateArena(2026, 5, Difficulty::kMedium, 2).yaml);
  EXPECT_EQ(GenerateArena(2026, 5, Difficulty::kMedium).name, "medium_2026_005");
  // A team arena is the pair's room with more robots in it.
  const auto pair = GenerateArena(2026, 5, Difficulty::kMedium);
  const auto trio = GenerateArena(2026, 5, Difficulty::kMedium, 3);
  EXPECT_EQ(pair.arena.size, trio.arena.size);
  EXPECT_EQ(pair.arena.robots[0].pose.position(), trio.arena.robots[0].pose.position());
}

TEST(ArenaGenerator, RefusesTeamsOutsideTwoToFive) {
  for (const int n : {-1, 0, 1, 6}) {
    try {
      GenerateArena(1, 0, Difficulty::kEasy, n);
      ADD_FAILURE() << n;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(n)), std::string::npos) << e.what();
    }
  }
}

sim::Arena Room(double wall_gap_m) {
  sim::Arena a;
  a.name = "room";
  a.size = {10, 6};
  a.endpoint.at = {9.95, 3};
  a.endpoint.facing_rad = kPi;
  a.robots = {{"r4", {1.5, 3, 0}}};
  // a wall across the room at x = 5 with a door of wall_gap_m at y in [3, 3 + gap]
  a.obstacles = {{{5, 0}, {5, 3}}, {{5, 3 + wall_gap_m}, {5, 6}}};
  return a;
}

TEST(CorridorCheck, NeedsADoorAtLeastOneMetreWide) {
  EXPECT_TRUE(CorridorCheck(Room(1.2)).solvable);
  const auto narrow = CorridorCheck(Room(0.8));
  EXPECT_FALSE(narrow.solvable);
  EXPECT_NE(narrow.why.find("r4"), std::string::npos) << narrow.why;
}

TEST(Layout, SegmentDistanceIsZeroWhenCrossing) {
  EXPECT_DOUBLE_EQ(detail::SegmentDistance({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}), 0.0);
  EXPECT_DOUBLE_EQ(detail::SegmentDistance({{0, 0}, {1, 0}}, {{0, 2}, {1, 2}}), 2.0);
}

}  // namespace
}  // namespace overwatch::arena
