#pragma once
// Running product missions from the acceptance tests: the real runner with the default
// behavior and default options, in-process, no pictures.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "overwatch/mission/mission_runner.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::testing {

// config/arenas/*.yaml, sorted.
std::vector<std::string> ShippedArenaFiles();
// "lab" for ".../lab.yaml"; gtest-safe (letters, digits, underscores).
std::string ArenaStem(const std::string& path);

// setup runs on the runner before Run (e.g. to install a drop hook).
mission::MissionResult RunMission(const sim::Arena& arena, std::uint64_t seed,
                                  const std::function<void(mission::MissionRunner&)>& setup = {},
                                  const mission::MissionOptions& options = {});

// A few lines for an assertion message: failures, each robot's end, transitions, messages.
std::string Describe(const mission::MissionResult& result);

}  // namespace overwatch::testing
