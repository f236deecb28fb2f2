// Issue 3 section 5 / 2: the same arena and seed give an identical report (wall time aside).
#include <gtest/gtest.h>

#include "mission_run.hpp"
#include "overwatch/mission/mission_report.hpp"

namespace overwatch::testing {
namespace {

nlohmann::json Comparable(const mission::MissionResult& r) {
  nlohmann::json report = mission::ReportJson(r, {});
  report.erase("wall_time_s");
  return report;
}

TEST(Determinism, SameSeedSameReport) {
  const sim::Arena arena = sim::LoadArena(std::string(OVERWATCH_ARENAS_DIR) + "/lab.yaml");
  const auto first = Comparable(RunMission(arena, 3));
  EXPECT_EQ(first, Comparable(RunMission(arena, 3)));
  EXPECT_NE(first, Comparable(RunMission(arena, 4))) << "the seed makes no difference";
}

}  // namespace
}  // namespace overwatch::testing
