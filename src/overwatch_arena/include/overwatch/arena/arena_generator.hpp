#pragma once
// Seeded random arenas of the documented format (docs/arenas.md, "Generated arenas"), for the
// rooms nobody tuned the behavior for. Deterministic: the same (seed, index, difficulty) gives
// the same arena, byte for byte, on every machine (std::mt19937_64 and own uniform draws; no
// std::*_distribution, whose output is implementation-defined).
//
// Every arena returned is valid (sim::ValidateArena) and solvable (CorridorCheck: a corridor
// at least 1 m wide joins every start to the endpoint).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/sim/arena.hpp"

namespace overwatch::arena {

// easy:   open rooms, 0-3 covers, at most 1 obstacle, no intruder.
// medium: cover never more than 5 m apart along the line of advance (every bound has cover
//         ahead), at any orientation; 1-3 obstacles; one intruder.
// hard:   narrow passages (partitions with a door), clutter, cover across the line of advance,
//         two intruders.
enum class Difficulty { kEasy, kMedium, kHard };
std::string_view to_string(Difficulty d);
// "easy" | "medium" | "hard"; empty when text is none of them.
std::optional<Difficulty> ParseDifficulty(std::string_view text);

struct GeneratedArena {
  std::string name;   // "<difficulty>_<seed>_<index>", index zero-padded to 3 digits
  std::string yaml;   // the file's text
  sim::Arena arena;   // yaml parsed back (source = name + ".yaml")
  int attempts = 1;   // layouts drawn until one was valid and solvable
};

// Team sizes the generator places (the mission's team rules, docs/arenas.md).
inline constexpr int kMinRobots = 2;
inline constexpr int kMaxRobots = 5;

// Arena number `index` of the set (seed, difficulty, robots). robots = 2 gives r4 and r5 side
// by side (the sets named in docs/behavior.md); 3 to 5 add r6, r7, r8 in a second rank 1.4 m
// ahead, and the name gets "_n<robots>". The same (seed, index, difficulty) draws the same room
// for every team size, but the extra starts keep cover and obstacles clear of them, so the
// layouts may differ beyond the room. Throws std::invalid_argument for robots outside 2..5, and
// std::runtime_error if no valid, solvable layout was found in 200 draws (never seen for any
// difficulty).
GeneratedArena GenerateArena(std::uint64_t seed, int index, Difficulty difficulty,
                             int robots = kMinRobots);
// Arenas 0 .. count-1 of the set.
std::vector<GeneratedArena> GenerateArenas(std::uint64_t seed, int count, Difficulty difficulty,
                                           int robots = kMinRobots);

// The YAML text of an arena built in code (what LoadArena reads back to an equal Arena,
// coordinates rounded to 1 mm, angles to 0.1 degree).
std::string ToYaml(const sim::Arena& arena);

}  // namespace overwatch::arena
