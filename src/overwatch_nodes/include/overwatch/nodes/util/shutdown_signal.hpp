#pragma once
// SIGINT/SIGTERM as a pollable file descriptor (signalfd), so that main loops wait on "data or
// shutdown" without a signal handler or global flag.
//
// Construct it first in main(), before any thread starts (DDS participants start threads): the
// signals are blocked in the constructing thread and every thread created after it.
#include <chrono>

namespace overwatch::nodes {

class ShutdownSignal {
 public:
  ShutdownSignal();  // throws std::runtime_error when signalfd fails
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  int fd() const { return fd_; }
  // True once SIGINT or SIGTERM has arrived; waits at most `timeout` for one.
  bool Wait(std::chrono::milliseconds timeout);
  bool requested() const { return requested_; }

 private:
  int fd_ = -1;
  bool requested_ = false;
};

}  // namespace overwatch::nodes
