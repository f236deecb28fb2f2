// `overwatch arena generate|bench` as a user runs them: files written, previews that decode,
// the same arenas for the same seed, the benchmark's files, bad options exit 2 on one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "child_process.hpp"

namespace overwatch::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

fs::path ArenaScratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("overwatch_arena_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ChildResult Arena(std::vector<std::string> args, seconds timeout = seconds(240)) {
  args.insert(args.begin(), OVERWATCH_ARENA_EXE);
  return RunChild(args, timeout);
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void ExpectArenaBadInput(const ChildResult& r, const std::string& needle) {
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(ArenaCli, GenerateWritesArenasAndPreviewsDeterministically) {
  const fs::path a = ArenaScratch("gen_a");
  const fs::path b = ArenaScratch("gen_b");
  for (const auto& dir : {a, b}) {
    const auto r = Arena({"generate", "--count", "3", "--seed", "5", "--out", dir.string(),
                          "--difficulty", "hard"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* stem : {"hard_5_000", "hard_5_001", "hard_5_002"}) {
    EXPECT_EQ(Read(a / (std::string(stem) + ".yaml")), Read(b / (std::string(stem) + ".yaml")));
    EXPECT_FALSE(cv::imread((a / (std::string(stem) + ".png")).string()).empty()) << stem;
  }
}

TEST(ArenaCli, BenchWritesResultsSummaryAndFailureSheet) {
  const fs::path dir = ArenaScratch("bench");
  ASSERT_EQ(Arena({"generate", "--count", "2", "--seed", "9", "--out", dir.string(),
                   "--difficulty", "easy"}).exit_code, 0);
  const auto r = Arena({"bench", dir.string(), "--seeds", "1", "--jobs", "2", "--out",
                        (dir / "out").string(), "--max-sim-time", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("bench: 2/2 runs"), std::string::npos) << r.err;
  const std::string csv = Read(dir / "out" / "results.csv");
  EXPECT_EQ(csv.rfind("arena,seed,success,bounds_in_cover,bounds_total,collisions,both_moving_s,"
                      "sim_time_s,max_bound_s,", 0), 0u) << csv;
  EXPECT_NE(csv.find("straight_line_s"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  const auto j = nlohmann::json::parse(Read(dir / "out" / "summary.json"));
  for (const char* key : {"runs", "success_rate", "in_cover_rate", "collisions", "both_moving_runs",
                          "long_bounds", "median_time_ratio"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["runs"], 2);
  EXPECT_EQ(j["success_rate"], 0.0);  // 20 s is too short for any mission: both failed
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.md"));
  const cv::Mat sheet = cv::imread((dir / "out" / "failures.png").string());
  EXPECT_GT(sheet.cols, 320);  // two tiles
}

TEST(ArenaCli, BadOptionsAreBadInputOnOneLine) {
  const fs::path dir = ArenaScratch("bad");
  ExpectArenaBadInput(Arena({"generate", "--count", "3", "--seed", "1", "--out", dir.string(),
                        "--difficulty", "brutal"}), "brutal");
  ExpectArenaBadInput(Arena({"generate", "--count", "0", "--seed", "1", "--out", dir.string()}), "--count");
  ExpectArenaBadInput(Arena({"generate", "--count", "2", "--out", dir.string()}), "--seed");
  ExpectArenaBadInput(Arena({"generate", "--count", "1", "--seed", "1", "--out", dir.string(),
                        "--robots", "6"}), "--robots");
  ExpectArenaBadInput(Arena({"generate", "--count", "1", "--seed", "1", "--out", dir.string(),
                        "--robots", "1"}), "--robots");
  ExpectArenaBadInput(Arena({"generate", "--count", "2", "--seed", "x", "--out", dir.string()}), "--seed");
  ExpectArenaBadInput(Arena({"generate", "--count", "1", "--seed", "1", "--out", "/proc/nope"}), "/proc/nope");
  ExpectArenaBadInput(Arena({"bench", "/nonexistent/arenas"}), "/nonexistent/arenas");
  ExpectArenaBadInput(Arena({"bench", dir.string()}), "no *.yaml");
  ExpectArenaBadInput(Arena({"bench", dir.string(), "--seeds", "3-1"}), "--seeds");
  ExpectArenaBadInput(Arena({"bench", dir.string(), "--jobs", "0"}), "--jobs");
  ExpectArenaBadInput(Arena({"bench"}), "DIR");
  ExpectArenaBadInput(Arena({}), "subcommand");
  std::ofstream(dir / "broken.yaml") << "name: x\nsize: [4, abc]\n";
  ExpectArenaBadInput(Arena({"bench", dir.string()}), "broken.yaml");
}

}  // namespace
}  // namespace overwatch::testing
