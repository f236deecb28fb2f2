#pragma once
// Random valid arenas in the YAML format of docs/arenas.md, for "arenas nobody has seen"
// (issue 3 section 5). Deterministic in the seed. The room size, the beacon's wall and place,
// the robots' starts and headings, and the number, orientation and place of covers and
// obstacles all vary; nothing is tuned to the shipped arenas.
#include <cstdint>
#include <string>

namespace overwatch::testing {

struct GeneratedArena {
  std::string name;  // "generated_<seed>"
  std::string yaml;
};

// Throws std::runtime_error if no valid layout was found for the seed (does not happen for
// the sizes used; every layout is checked with sim::ParseArenaText).
GeneratedArena RandomArena(std::uint64_t seed);

}  // namespace overwatch::testing
