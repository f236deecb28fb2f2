#include "overwatch/mission/mission_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

namespace overwatch::mission {
namespace {

MissionResult Sample() {
  MissionResult r;
  r.arena = "lab";
  r.seed = 7;
  r.sim_time_s = 100;
  RobotResult robot;
  robot.name = "r4";
  robot.final_state = behavior::State::kEnd;
  robot.reached_endpoint = true;
  robot.end_time_s = 95.0;
  r.robots.push_back(robot);
  robot.name = "r5";
  robot.final_state = behavior::State::kWatch;
  robot.reached_endpoint = false;
  robot.end_time_s.reset();
  r.robots.push_back(robot);
  Bound b;
  b.robot = "r4";
  b.ended_in = behavior::State::kEnd;
  b.cover_distance_m = std::numeric_limits<double>::infinity();
  r.bounds.push_back(b);
  r.failures.push_back({FailureKind::kTimedOut, "r5", "r5 still in WATCH"});
  r.messages.sent = 12;
  r.messages.received = 11;
  return r;
}

TEST(MissionReport, HasTheIssueKeysWithRobotsByName) {
  const auto j = ReportJson(Sample(), {});
  for (const char* key : {"arena", "seed", "success", "sim_time_s", "wall_time_s", "robots",
                          "both_moving_s", "bounds_in_cover", "bounds_total", "danger_events",
                          "messages"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["robots"]["r4"]["final_state"], "END");
  EXPECT_EQ(j["robots"]["r4"]["reached_endpoint"], true);
  EXPECT_EQ(j["robots"]["r5"]["final_state"], "WATCH");
  EXPECT_TRUE(j["robots"]["r5"]["end_time_s"].is_null());
  EXPECT_EQ(j["messages"]["sent"], 12);
  EXPECT_EQ(j["messages"]["received"], 11);
  EXPECT_EQ(j["failures"][0]["kind"], "timed_out");
}

// Issue 12: every robot of a team by name, and max_movers.
TEST(MissionReport, ATeamsReportHasEveryRobotAndMaxMovers) {
  MissionResult r = Sample();
  for (const char* name : {"r6", "r7", "r8"}) {
    RobotResult robot;
    robot.name = name;
    robot.final_state = behavior::State::kEnd;
    robot.reached_endpoint = true;
    r.robots.push_back(robot);
  }
  r.max_movers = 1;
  const auto j = ReportJson(r, {});
  EXPECT_EQ(j["robots"].size(), 5u);
  for (const char* name : {"r4", "r5", "r6", "r7", "r8"}) EXPECT_TRUE(j["robots"].contains(name));
  EXPECT_EQ(j["robots"]["r8"]["final_state"], "END");
  EXPECT_EQ(j["max_movers"], 1);
}

TEST(MissionReport, NonFiniteNumbersAreNull) {
  const auto j = ReportJson(Sample(), {});
  EXPECT_TRUE(j["bounds"][0]["cover_distance_m"].is_null());
  EXPECT_EQ(j["bounds"][0]["intermediate"], false);
}

TEST(MissionReport, RecordsTheOptionsThatShapeTheRun) {
  MissionOptions options;
  options.channel.loss_probability = 0.25;
  options.rates.camera_hz = 5;
  const auto j = ReportJson(Sample(), options);
  EXPECT_EQ(j["options"]["channel"]["loss_probability"], 0.25);
  EXPECT_EQ(j["options"]["rates_hz"]["camera"], 5.0);
}

TEST(MissionReport, WritesParsableJsonAndNamesABadPath) {
  const std::string path = ::testing::TempDir() + "/mission_report_test.json";
  WriteReport(path, ReportJson(Sample(), {}));
  std::ifstream in(path);
  EXPECT_EQ(nlohmann::json::parse(in)["seed"], 7);
  try {
    WriteReport("/nonexistent/dir/report.json", {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/report.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace overwatch::mission
