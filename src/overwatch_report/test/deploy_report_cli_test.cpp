// overwatch_deploy_report on bad command lines and bad files (house rule: one line naming the
// option / file / line and the value, exit code 2, no report written). Each case runs the real
// executable of this build tree on fixtures in a fresh temp dir. The nodes' executables have the
// same suite in overwatch_nodes/test/cli_bad_input_test.cpp; `ctest -R CliBad` runs both.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace overwatch::report {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;
  std::vector<std::string> args;    // after the program; @DIR@: the temp dir
  std::vector<std::string> expect;  // substrings of the one line of output
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string Lab() { return std::string(OVERWATCH_SOURCE_ROOT) + "/config/arenas/lab.yaml"; }

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string Replace(std::string s, const std::string& key, const std::string& value) {
  for (auto at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
    s.replace(at, key.size(), value);
  }
  return s;
}

// The files the cases name: arenas with one bad key or value, valid and broken logs.
void WriteFixtures(const fs::path& dir) {
  const std::string lab = ReadAll(Lab());
  Write(dir / "bad_key.yaml", Replace(lab, "wall_height:", "wal_height:"));
  Write(dir / "bad_value.yaml", Replace(lab, "wall_height: 1.0", "wall_height: tall"));
  const std::string header =
      "t_s,robot,x_m,y_m,yaw_rad,linear_mps,angular_radps,distance_m,collisions\n";
  Write(dir / "truth.csv", header + "0,r4,1.3,3.2,0,0,0,0,0\n0,r5,1.3,4.8,0,0,0,0,0\n");
  Write(dir / "truth_truncated.csv", header + "0,r4,1.3,3.2,0,0,0,0,0\n0,r5,1.3,4.");
  Write(dir / "truth_garbage.csv", header + "\x01\xff garbage \x7f\n0,r5,1.3,4.8,0,0,0,0,0\n");
  const std::string tick = R"({"t":0,"state":"START","v":0,"w":0})";
  Write(dir / "behavior.jsonl", tick + "\n" + R"({"t":1,"end":"MISSION_DONE"})" + "\n");
  Write(dir / "behavior_garbage.jsonl", tick + "\n\x01\xfe{{not json\n" + tick + "\n");
  Write(dir / "behavior_truncated.jsonl", tick + "\n" + R"({"t":1,"sta)" + "\n" + tick + "\n");
  Write(dir / "behavior_bad_state.jsonl", R"({"t":0,"state":"DANCING","v":0,"w":0})" "\n");
}

// Runs the program with args (no shell), its stdout and stderr into `log`; the exit status.
int RunReport(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(OVERWATCH_DEPLOY_REPORT)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneLineNamingTheInputAndExitCode2) {
  char pattern[] = "/tmp/ow_report_cli_XXXXXX";
  ASSERT_NE(mkdtemp(pattern), nullptr);
  const fs::path dir(pattern);
  WriteFixtures(dir);
  std::vector<std::string> args;
  for (const std::string& a : GetParam().args) args.push_back(Replace(a, "@DIR@", dir.string()));
  const int code = RunReport(args, dir / "output.log");
  const std::string out = ReadAll(dir / "output.log");
  EXPECT_EQ(code, 2) << out;
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.find('\n'), out.size() - 1) << "expected exactly one line:\n" << out;
  for (const std::string& e : GetParam().expect) {
    const std::string want = Replace(e, "@DIR@", dir.string());
    EXPECT_NE(out.find(want), std::string::npos) << "'" << want << "' not in: " << out;
  }
  EXPECT_FALSE(fs::exists(dir / "report.json")) << "a report was written";
  fs::remove_all(dir);
}

std::vector<BadInput> Cases() {
  auto report = [](const std::string& arena, const std::string& truth,
                   const std::string& behavior) {
    return std::vector<std::string>{"--arena", arena, "--truth-log", truth,
                                    "--behavior-log", "r4=" + behavior, "--behavior-log",
                                    "r5=@DIR@/behavior.jsonl", "--report", "@DIR@/report.json"};
  };
  const std::string lab = Lab();
  const std::string truth = "@DIR@/truth.csv", behavior = "@DIR@/behavior.jsonl";
  std::vector<std::string> unknown = report(lab, truth, behavior);
  unknown.push_back("--bogus");
  std::vector<std::string> network = report(lab, truth, behavior);
  network.insert(network.end(), {"--network", "@DIR@/none.json"});
  std::vector<std::string> level = report(lab, truth, behavior);
  level.insert(level.end(), {"--log-level", "loud"});
  std::vector<std::string> share = report(lab, truth, behavior);
  share.insert(share.end(), {"--share-cover", "maybe"});
  return {
      {"report_unknown_option", unknown, {"--bogus"}},
      {"report_missing_truth_log", {"--arena", lab, "--report", "@DIR@/report.json"},
       {"required"}},
      {"report_arena_missing", report("@DIR@/none.yaml", truth, behavior), {"@DIR@/none.yaml"}},
      {"report_arena_bad_key", report("@DIR@/bad_key.yaml", truth, behavior),
       {"@DIR@/bad_key.yaml", "wal_height"}},
      {"report_arena_bad_value", report("@DIR@/bad_value.yaml", truth, behavior),
       {"@DIR@/bad_value.yaml", "wall_height", "tall"}},
      {"report_truth_truncated", report(lab, "@DIR@/truth_truncated.csv", behavior),
       {"@DIR@/truth_truncated.csv:3"}},
      {"report_truth_garbage", report(lab, "@DIR@/truth_garbage.csv", behavior),
       {"@DIR@/truth_garbage.csv:2"}},
      {"report_truth_missing", report(lab, "@DIR@/none.csv", behavior), {"@DIR@/none.csv"}},
      {"report_behavior_garbage", report(lab, truth, "@DIR@/behavior_garbage.jsonl"),
       {"@DIR@/behavior_garbage.jsonl:2"}},
      {"report_behavior_truncated", report(lab, truth, "@DIR@/behavior_truncated.jsonl"),
       {"@DIR@/behavior_truncated.jsonl:2"}},
      {"report_behavior_bad_state", report(lab, truth, "@DIR@/behavior_bad_state.jsonl"),
       {"@DIR@/behavior_bad_state.jsonl:1", "DANCING"}},
      {"report_behavior_no_robot", {"--arena", lab, "--truth-log", truth, "--behavior-log",
                                    behavior, "--report", "@DIR@/report.json"},
       {"--behavior-log", behavior}},
      {"report_network_missing", network, {"@DIR@/none.json"}},
      {"report_log_level_bogus", level, {"--log-level", "loud"}},
      {"report_share_cover_maybe", share, {"--share-cover", "maybe"}},
  };
}

INSTANTIATE_TEST_SUITE_P(DeployReport, CliBadInput, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace overwatch::report
