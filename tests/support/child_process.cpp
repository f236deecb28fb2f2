#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace overwatch::testing {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Waits for pid until the deadline; true when it exited, with its wait status.
bool WaitUntil(pid_t pid, std::chrono::steady_clock::time_point deadline, int& status) {
  while (std::chrono::steady_clock::now() < deadline) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return true;
    if (done < 0 && errno != EINTR) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // poll interval, not a wait
  }
  return false;
}

}  // namespace

ChildResult RunChild(const std::vector<std::string>& argv, std::chrono::seconds timeout) {
  char out_path[] = "/tmp/overwatch_child_out_XXXXXX";
  char err_path[] = "/tmp/overwatch_child_err_XXXXXX";
  const int out_fd = mkstemp(out_path);
  const int err_fd = mkstemp(err_path);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_fd);
  close(err_fd);
  ChildResult result;
  if (rc == 0) {
    int status = 0;
    if (WaitUntil(pid, std::chrono::steady_clock::now() + timeout, status)) {
      result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    } else {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      result.timed_out = true;
    }
  }
  result.out = Slurp(out_path);
  result.err = Slurp(err_path);
  std::remove(out_path);
  std::remove(err_path);
  if (rc != 0) throw std::runtime_error("cannot start " + argv.at(0));
  return result;
}

}  // namespace overwatch::testing
