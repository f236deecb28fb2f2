// The `overwatch mission` command line as a user runs it: exit codes 0/1/2, one-line errors on
// bad input, the report's keys, pictures that decode, the same report for the same seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "child_process.hpp"

namespace overwatch::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

std::string Lab() { return std::string(OVERWATCH_ARENAS_DIR) + "/lab.yaml"; }

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("overwatch_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ChildResult Overwatch(std::vector<std::string> args, seconds timeout = seconds(240)) {
  args.insert(args.begin(), OVERWATCH_EXE);
  return RunChild(args, timeout);
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Exit code 2 and exactly one line on stderr that contains every one of `needles`.
void ExpectBadInput(const ChildResult& r, const std::vector<std::string>& needles) {
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  for (const auto& needle : needles) EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(Cli, SuccessExitsZeroWithReportAndPictures) {
  const fs::path dir = Scratch("success");
  const auto r = Overwatch({"mission", "--arena", Lab(), "--seed", "1", "--out-dir", dir.string(),
                            "--no-frames"});  // frames: ReportHasTheIssueKeysAndPicturesDecode
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_TRUE(fs::exists(dir / "report.json")) << r.out;
  const auto report = ReadJson(dir / "report.json");
  EXPECT_EQ(report["success"], true);
  EXPECT_NE(r.out.find((dir / "report.json").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((dir / "arena.png").string()), std::string::npos) << r.out;
}

TEST(Cli, FailureExitsOneAndStillReports) {
  const fs::path dir = Scratch("failure");
  const fs::path report = dir / "short.json";
  const auto r = Overwatch({"mission", "--arena", Lab(), "--max-sim-time", "3", "--report",
                            report.string(), "--out-dir", (dir / "pictures").string()});
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = ReadJson(report);
  EXPECT_EQ(j["success"], false);
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 3.0);
}

TEST(Cli, ReportHasTheIssueKeysAndPicturesDecode) {
  const fs::path dir = Scratch("keys");
  const auto r = Overwatch({"mission", "--arena", Lab(), "--max-sim-time", "30", "--out-dir",
                            dir.string(), "--quiet"});
  ASSERT_FALSE(r.timed_out);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  const auto j = ReadJson(dir / "report.json");
  for (const char* key : {"arena", "seed", "success", "sim_time_s", "wall_time_s", "robots",
                          "both_moving_s", "bounds_in_cover", "bounds_total", "danger_events",
                          "messages"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["messages"].contains("sent") && j["messages"].contains("received"));
  ASSERT_EQ(j["robots"].size(), 2u);
  for (const auto& [name, robot] : j["robots"].items()) {
    for (const char* key : {"reached_endpoint", "final_state", "bounds", "distance_m", "collisions"}) {
      EXPECT_TRUE(robot.contains(key)) << name << "." << key;
    }
  }
  const cv::Mat map = cv::imread((dir / "arena.png").string());
  EXPECT_FALSE(map.empty());
  const auto frames = j["pictures"]["frames"];
  EXPECT_FALSE(frames.empty()) << "no annotated frame at the START transitions";
  for (const auto& f : frames) {
    const std::string path = f.get<std::string>();
    if (fs::path(path).extension() == ".png") {
      EXPECT_FALSE(cv::imread(path).empty()) << path;
    }
  }
}

TEST(Cli, SameSeedSameReportAcrossProcesses) {
  const fs::path dir = Scratch("determinism");
  std::vector<nlohmann::json> reports;
  for (const char* name : {"a.json", "b.json"}) {
    const auto r = Overwatch({"mission", "--arena", Lab(), "--seed", "5", "--max-sim-time", "60",
                              "--quiet", "--report", (dir / name).string()});
    ASSERT_FALSE(r.timed_out);
    reports.push_back(ReadJson(dir / name));
    reports.back().erase("wall_time_s");
  }
  EXPECT_EQ(reports[0], reports[1]);
}

TEST(Cli, MissingArenaFileIsBadInput) {
  ExpectBadInput(Overwatch({"mission", "--arena", "/nonexistent/arena.yaml"}),
                 {"/nonexistent/arena.yaml"});
}

TEST(Cli, BadArenaNamesFileAndKey) {
  const fs::path dir = Scratch("bad_arena");
  std::ifstream lab(Lab());
  std::string text((std::istreambuf_iterator<char>(lab)), std::istreambuf_iterator<char>());
  const auto at = text.find("endpoint:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "endpiont:");
  const fs::path bad = dir / "typo.yaml";
  std::ofstream(bad) << text;
  ExpectBadInput(Overwatch({"mission", "--arena", bad.string()}), {bad.string(), "endp"});
}

TEST(Cli, BadOptionsAreBadInputOnOneLine) {
  ExpectBadInput(Overwatch({"mission", "--arena", Lab(), "--seed", "abc"}), {"--seed"});
  ExpectBadInput(Overwatch({"mission", "--arena", Lab(), "--msg-loss", "1.5"}), {"--msg-loss"});
  ExpectBadInput(Overwatch({"mission", "--arena", Lab(), "--no-such-option"}), {"no-such-option"});
  ExpectBadInput(Overwatch({"mission", "--arena", Lab(), "--camera-size", "big"}), {"--camera-size"});
  ExpectBadInput(Overwatch({"mission"}), {"--arena"});
  ExpectBadInput(Overwatch({}), {"subcommand"});
  ExpectBadInput(Overwatch({"mission", "--arena", Lab(), "--report", "/nonexistent/dir/r.json"}),
                 {"/nonexistent/dir"});
}

TEST(Cli, HelpExitsZero) {
  const auto r = Overwatch({"mission", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--msg-loss"), std::string::npos);
}

}  // namespace
}  // namespace overwatch::testing
