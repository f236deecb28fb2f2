#pragma once
// Runs a program as a child process for the command-line tests, with its stdout and stderr
// captured, and a deadline: a child still running at the deadline is killed (by its PID) and
// reported as timed out, so a hanging command fails the test instead of hanging it.
#include <chrono>
#include <string>
#include <vector>

namespace overwatch::testing {

struct ChildResult {
  int exit_code = -1;   // -1 when killed by a signal or timed out
  bool timed_out = false;
  std::string out;
  std::string err;
};

// argv[0] is the program path. Throws std::runtime_error if it cannot be started.
ChildResult RunChild(const std::vector<std::string>& argv, std::chrono::seconds timeout);

}  // namespace overwatch::testing
