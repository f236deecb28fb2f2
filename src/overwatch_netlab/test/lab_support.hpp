#pragma once
// Support of the lab tests: commands run to completion or in the background (stopped by PID),
// and a Lab made by deploy/netns.sh for the test and removed when it ends. Tests that need
// namespaces call SKIP_UNLESS_ROOT() first.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern char** environ;

#define SKIP_UNLESS_ROOT()                                                                  \
  do {                                                                                      \
    if (geteuid() != 0) GTEST_SKIP() << "needs root (network namespaces, iptables, tc)"; \
  } while (0)

namespace overwatch::netlab::testing {

using std::chrono::milliseconds;
using SteadyClock = std::chrono::steady_clock;

inline std::string NetnsSh() { return std::string(OVERWATCH_SOURCE_ROOT) + "/deploy/netns.sh"; }
inline std::string Tool(const std::string& name) {
  return std::string(OVERWATCH_NETLAB_BIN_DIR) + "/" + name;
}

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A process started with the netlab tools first on PATH, its stdout and stderr in a temp file.
class Process {
 public:
  explicit Process(std::vector<std::string> argv) {
    static int serial = 0;
    out_ = ::testing::TempDir() + "/netlab_proc_" + std::to_string(getpid()) + "_" +
           std::to_string(serial++) + ".log";
    const char* path = std::getenv("PATH");
    const std::string path_env = "PATH=" + std::string(OVERWATCH_NETLAB_BIN_DIR) + ":" +
                                 (path ? path : "/usr/sbin:/usr/bin:/sbin:/bin");
    std::vector<char*> env;
    for (char** e = environ; *e; ++e) {
      if (std::string(*e).rfind("PATH=", 0) != 0) env.push_back(*e);
    }
    std::string path_copy = path_env;
    env.push_back(path_copy.data());
    env.push_back(nullptr);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    const int rc = posix_spawnp(&pid_, args[0], &fa, nullptr, args.data(), env.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  ~Process() {
    Stop();
    std::remove(out_.c_str());
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  std::string Output() const { return Slurp(out_); }
  std::optional<int> Poll() {
    int st = 0;
    if (!status_ && waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    return status_;
  }
  std::optional<int> Wait(milliseconds deadline) {
    const auto until = SteadyClock::now() + deadline;
    while (!Poll() && SteadyClock::now() < until) {
      std::this_thread::sleep_for(milliseconds(10));  // re-check interval of a bounded wait
    }
    return Poll();
  }
  // Until `text` appears in the output (or the process ends, or the deadline passes).
  bool WaitFor(const std::string& text, milliseconds deadline) {
    const auto until = SteadyClock::now() + deadline;
    while (SteadyClock::now() < until) {
      if (Output().find(text) != std::string::npos) return true;
      if (Poll()) break;
      std::this_thread::sleep_for(milliseconds(10));  // re-check interval of a bounded wait
    }
    return Output().find(text) != std::string::npos;
  }
  void Stop() {
    if (Poll()) return;
    kill(pid_, SIGTERM);
    if (!Wait(milliseconds(5000))) {
      kill(pid_, SIGKILL);
      Wait(milliseconds(5000));
    }
  }

 private:
  pid_t pid_ = -1;
  std::string out_;
  std::optional<int> status_;
};

struct Result {
  int code = -1;
  std::string output;
};

// Runs argv to completion (at most `deadline`, then it is killed: code -1).
inline Result RunCommand(std::vector<std::string> argv, milliseconds deadline = milliseconds(60000)) {
  Process p(std::move(argv));
  const std::optional<int> code = p.Wait(deadline);
  return {code.value_or(-1), p.Output()};
}

struct Node {
  std::string netns;
  std::string address;
};

// A lab made by `deploy/netns.sh up --owner <this test process>` with these options, removed
// by `deploy/netns.sh down` when destroyed. ok() is false (and error() says why) if up failed.
class Lab {
 public:
  explicit Lab(std::vector<std::string> options) {
    std::vector<std::string> argv{"/bin/bash", NetnsSh(), "up", "--owner", std::to_string(getpid())};
    argv.insert(argv.end(), options.begin(), options.end());
    const Result r = RunCommand(argv);
    output_ = r.output;
    if (r.code != 0) return;
    std::istringstream lines(r.output);
    std::string kind, a, b, c;
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      words >> kind >> a >> b >> c;
      if (kind == "lab") tag_ = a, subnet_ = b;
      if (kind == "node") nodes_[a] = {b, c};
    }
  }
  ~Lab() { Down(); }
  Lab(const Lab&) = delete;
  Lab& operator=(const Lab&) = delete;

  bool ok() const { return !tag_.empty(); }
  const std::string& error() const { return output_; }
  const std::string& tag() const { return tag_; }
  const std::string& subnet() const { return subnet_; }
  const Node& node(const std::string& name) const { return nodes_.at(name); }
  std::string dir() const { return "/run/overwatch_netlab/" + tag_; }

  // argv prefix that runs a command in NODE's namespace with the lab's config of `vendor`.
  std::vector<std::string> In(const std::string& node, const std::string& vendor = "fastdds") const {
    return {"/bin/bash", NetnsSh(), "exec", tag_, node, "--vendor", vendor};
  }
  Result Down() {
    if (tag_.empty()) return {};
    const Result r = RunCommand({"/bin/bash", NetnsSh(), "down", tag_});
    tag_.clear();
    return r;
  }

 private:
  std::string tag_, subnet_, output_;
  std::map<std::string, Node> nodes_;
};

inline std::vector<std::string> Cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// UDP probes from node `from` to node `to` of `lab`; the sink's summary (empty on failure,
// with the reason added to the test's failures).
inline nlohmann::json Probe(const Lab& lab, const std::string& from, const std::string& to,
                            int count, int interval_us, int size = 64, int port = 9500) {
  Process sink(Cat(lab.In(to), {Tool("overwatch_netlab_probe"), "sink", "--port",
                                std::to_string(port), "--count", std::to_string(count),
                                "--idle-ms", "1500", "--timeout-s", "120"}));
  if (!sink.WaitFor("ready", milliseconds(10000))) {
    ADD_FAILURE() << "sink did not start: " << sink.Output();
    return {};
  }
  const Result source = RunCommand(Cat(lab.In(from), {Tool("overwatch_netlab_probe"), "source", "--to",
                                               lab.node(to).address + ":" + std::to_string(port),
                                               "--count", std::to_string(count), "--interval-us",
                                               std::to_string(interval_us), "--size",
                                               std::to_string(size)}));
  EXPECT_EQ(source.code, 0) << source.output;
  if (!sink.Wait(milliseconds(120000))) {
    ADD_FAILURE() << "sink did not end";
    return {};
  }
  const std::string out = sink.Output();
  const auto brace = out.find('{');
  if (brace == std::string::npos) {
    ADD_FAILURE() << "no summary: " << out;
    return {};
  }
  return nlohmann::json::parse(out.substr(brace));
}

}  // namespace overwatch::netlab::testing
