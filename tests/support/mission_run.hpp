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

// The product's options: defaults, every robot the shipped ATRV-Jr (config/robots/atrv_jr.yaml).
mission::MissionOptions ProductOptions();

// setup runs on the runner before Run (e.g. to install a drop hook).
mission::MissionResult RunMission(const sim::Arena& arena, std::uint64_t seed,
                                  const std::function<void(mission::MissionRunner&)>& setup = {},
                                  const mission::MissionOptions& options = ProductOptions());

// A few lines for an assertion message: failures, each robot's end, transitions, messages.
std::string Describe(const mission::MissionResult& result);

}  // namespace overwatch::testing
