#pragma once
// The checks of a successful whole lab mission run by deploy/launch_sim.sh (LaunchSim), shared
// by the mission tests here and overwatch_cli's recorded-mission test.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "process_harness.hpp"
#include "temp_dir.hpp"

namespace overwatch::nodes::testing {

// <dir>/out/report.json, parsed.
inline nlohmann::json Report(const TempDir& dir) {
  std::ifstream in(dir / "out/report.json");
  return nlohmann::json::parse(in);
}

inline constexpr std::chrono::milliseconds kMissionDeadline{1500 * 1000};

// Waits for launch_sim to end (kMissionDeadline), then expects exit 0 and a report of both
// robots at their endpoints, no collision, never both moving, MISSION_DONE, messages exchanged,
// and the pictures; shared cover off (the default): no behavior sent or queued a cover sighting
// (its end line says "cover sharing off", with no "NOT sent": the behavior's outbox stayed empty).
inline void ExpectSuccessfulMission(const TempDir& dir, Child& launch, const std::string& vendors) {
  const std::optional<int> code = launch.WaitExit(kMissionDeadline);
  ASSERT_TRUE(code.has_value()) << "mission still running:\n" << launch.Log();
  EXPECT_EQ(*code, 0) << launch.Log();
  const nlohmann::json r = Report(dir);
  EXPECT_TRUE(r.at("success").get<bool>()) << r.at("failures").dump();
  EXPECT_EQ(r.at("both_moving_s").get<double>(), 0.0);
  for (const char* robot : {"r4", "r5"}) {
    EXPECT_TRUE(r.at("robots").at(robot).at("reached_endpoint").get<bool>()) << robot;
    EXPECT_EQ(r.at("robots").at(robot).at("collisions").get<int>(), 0) << robot;
    EXPECT_EQ(r.at("deployment").at("behavior_end").at(robot), "MISSION_DONE") << robot;
    std::ifstream in(dir / ("out/" + std::string(robot) + "_behavior.log"));
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(log.find("cover sharing off"), std::string::npos) << robot << ":\n" << log;
    EXPECT_EQ(log.find("NOT sent"), std::string::npos) << robot << ":\n" << log;
  }
  EXPECT_EQ(r.at("deployment").at("share_cover"), false);
  EXPECT_GT(r.at("messages").at("received").get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out/arena.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/map.png"));
  EXPECT_NE(launch.Log().find("launch_sim: report"), std::string::npos);
  ::testing::Test::RecordProperty("vendors", vendors);
  ::testing::Test::RecordProperty("sim_time_s", std::to_string(r.at("sim_time_s").get<double>()));
  ::testing::Test::RecordProperty("wall_time_s", std::to_string(r.at("wall_time_s").get<double>()));
}

}  // namespace overwatch::nodes::testing
