#pragma once
// End-to-end test support: child processes started by the test and stopped by PID, waits on
// conditions with deadlines, and cleanup of the Fast DDS shared-memory files the test's
// processes left behind. Header-only; used by the e2e tests only.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace overwatch::nodes::testing {

using Clock = std::chrono::steady_clock;

// Polls pred every `every` until it holds or the deadline passes; returns its last value.
inline bool WaitUntil(const std::function<bool()>& pred, std::chrono::milliseconds deadline,
                      std::chrono::milliseconds every = std::chrono::milliseconds(20)) {
  const auto until = Clock::now() + deadline;
  while (Clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(every);  // the re-check interval of a bounded wait
  }
  return pred();
}

// One child process; stopped by PID (SIGTERM, deadline, SIGKILL) when destroyed.
class Child {
 public:
  // argv[0] is the program path; env entries "K=V" are added to (or replace) this process's.
  // own_group: the child leads a new process group (SignalGroup() then reaches it and
  // everything it starts, as a terminal's Ctrl-C does).
  Child(std::vector<std::string> argv, const std::map<std::string, std::string>& env,
        const std::string& log_path, bool own_group = false)
      : name_(std::filesystem::path(argv.at(0)).filename()), log_(log_path), own_group_(own_group) {
    std::map<std::string, std::string> merged;
    for (char** e = environ; *e; ++e) {
      const std::string kv(*e);
      const auto eq = kv.find('=');
      if (eq != std::string::npos) merged[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    for (const auto& [k, v] : env) merged[k] = v;
    std::vector<std::string> env_strings;
    for (const auto& [k, v] : merged) env_strings.push_back(k + "=" + v);
    std::vector<char*> cargv, cenv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    for (auto& e : env_strings) cenv.push_back(e.data());
    cenv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    short flags = POSIX_SPAWN_SETSIGMASK;
    if (own_group) {
      posix_spawnattr_setpgroup(&attr, 0);
      flags |= POSIX_SPAWN_SETPGROUP;
    }
    posix_spawnattr_setflags(&attr, flags);
    const int rc = posix_spawn(&pid_, cargv[0], &actions, &attr, cargv.data(), cenv.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  ~Child() { Stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& name() const { return name_; }
  const std::string& log_path() const { return log_; }

  // The exit status once the process has ended (reaps it); nullopt while it runs.
  std::optional<int> Poll() {
    if (status_) return status_;
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    return status_;
  }
  std::optional<int> WaitExit(std::chrono::milliseconds deadline) {
    WaitUntil([this] { return Poll().has_value(); }, deadline);
    return Poll();
  }
  void Signal(int sig) {
    if (!Poll()) kill(pid_, sig);
  }
  // To the child's whole process group (only for own_group children).
  void SignalGroup(int sig) {
    if (!Poll()) kill(-pid_, sig);
  }
  // SIGTERM, up to `deadline` to exit, then SIGKILL. Returns the exit status. An own_group
  // child gets both as a group, and SIGKILL goes to its group in any case: nothing it started
  // outlives the test.
  int Stop(std::chrono::milliseconds deadline = std::chrono::milliseconds(5000)) {
    const pid_t target = own_group_ ? -pid_ : pid_;
    if (!Poll()) {
      kill(target, SIGTERM);
      if (!WaitExit(own_group_ ? 3 * deadline : deadline)) {
        kill(target, SIGKILL);
        WaitExit(std::chrono::milliseconds(5000));
      }
    }
    if (own_group_) kill(-pid_, SIGKILL);  // stragglers of a leader that has exited; ESRCH if none
    return status_.value_or(-1);
  }
  std::string Log() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string name_;
  std::string log_;
  bool own_group_ = false;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Shared-memory files of Fast DDS that appeared after construction and that no process maps
// or holds open are removed on Cleanup() (and on destruction).
class ShmJanitor {
 public:
  ShmJanitor() : before_(List()) {}
  ~ShmJanitor() { Cleanup(); }
  void Cleanup() const {
    const std::set<std::string> in_use = InUse();
    for (const std::string& f : List()) {
      if (before_.count(f) || !IsFastDds(f)) continue;
      if (in_use.count("/dev/shm/" + f)) continue;
      std::error_code ec;
      std::filesystem::remove("/dev/shm/" + f, ec);
    }
  }
  // New Fast DDS files still present (for a test to assert none leaked).
  std::vector<std::string> Leftovers() const {
    std::vector<std::string> out;
    const std::set<std::string> in_use = InUse();
    for (const std::string& f : List()) {
      if (!before_.count(f) && IsFastDds(f) && !in_use.count("/dev/shm/" + f)) out.push_back(f);
    }
    return out;
  }

 private:
  static bool IsFastDds(const std::string& f) {
    return f.rfind("fastrtps_", 0) == 0 || f.rfind("fast_datasharing_", 0) == 0 ||
           f.rfind("sem.fastrtps_", 0) == 0;
  }
  static std::set<std::string> List() {
    std::set<std::string> names;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) {
      names.insert(e.path().filename());
    }
    return names;
  }
  // Paths under /dev/shm that some other process maps or has open. This process is left out:
  // Fast DDS keeps the segments of dead peers mapped after its participants are gone.
  static std::set<std::string> InUse() {
    std::set<std::string> used;
    std::error_code ec;
    const std::string self = std::to_string(getpid());
    for (const auto& proc : std::filesystem::directory_iterator("/proc", ec)) {
      const std::string pid = proc.path().filename();
      if (pid.find_first_not_of("0123456789") != std::string::npos || pid == self) continue;
      std::ifstream maps(proc.path() / "maps");
      std::string line;
      while (std::getline(maps, line)) {
        const auto at = line.find("/dev/shm/");
        if (at != std::string::npos) used.insert(line.substr(at));
      }
      std::error_code fd_ec;
      for (const auto& fd : std::filesystem::directory_iterator(proc.path() / "fd", fd_ec)) {
        std::error_code link_ec;
        const auto target = std::filesystem::read_symlink(fd.path(), link_ec).string();
        if (!link_ec && target.rfind("/dev/shm/", 0) == 0) used.insert(target);
      }
    }
    return used;
  }
  std::set<std::string> before_;
};

}  // namespace overwatch::nodes::testing
