#pragma once
// A node's wait set: DDS readers' data callbacks (any vendor thread) and a second descriptor
// (the ShutdownSignal's) wake one waiting thread, which sleeps in poll() meanwhile, so a node
// loop runs when something arrived or a deadline passed, never on a polling period.
// Notify() is async-signal-safe and never blocks (an eventfd counter); Wait() is for one thread.
#include <chrono>
#include <functional>

namespace overwatch::nodes {

class WakeSet {
 public:
  WakeSet();  // throws std::runtime_error when eventfd fails
  ~WakeSet();
  WakeSet(const WakeSet&) = delete;
  WakeSet& operator=(const WakeSet&) = delete;

  // Wakes the waiter (or makes its next Wait return at once).
  void Notify();
  // For dds::EventCallbacks::on_data: a callable that notifies this set (which must outlive it).
  std::function<void()> Notifier() {
    return [this] { Notify(); };
  }
  // Waits until notified, `fd` (if >= 0) is readable, or `timeout` passes (0: just checks).
  // Clears the notifications it saw. Returns true when fd is readable (it is not read).
  bool Wait(std::chrono::nanoseconds timeout, int fd = -1);

 private:
  int event_fd_ = -1;
};

}  // namespace overwatch::nodes
