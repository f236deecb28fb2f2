#pragma once
// The bridge's drive-command safety: when no drive command has arrived for `deadline` (the
// `commands` QoS deadline, 500 ms by default), the base must be stopped. Wall-clock time,
// passed in as nanoseconds of a monotonic clock: a stalled or dead commander is a wall-time
// fact, whatever the sim clock does (docs/deployment.md, "Safety").
#include <cstdint>
#include <optional>

namespace overwatch::nodes {

class CommandWatchdog {
 public:
  explicit CommandWatchdog(std::int64_t deadline_ns);

  // A drive command arrived at now_ns (the base now moves as commanded).
  void OnCommand(std::int64_t now_ns);
  // True exactly once per silence: at the first call at or after last command + deadline.
  // Before the first command the base is at rest and nothing needs stopping.
  bool StopDue(std::int64_t now_ns);
  // True from a StopDue that returned true until the next command.
  bool stopped() const { return stopped_; }
  // When StopDue will next return true (nanoseconds, the clock of OnCommand); none while no
  // command is armed. For callers that sleep until then.
  std::optional<std::int64_t> due_ns() const {
    if (!armed_) return std::nullopt;
    return last_ns_ + deadline_ns_;
  }
  int stops() const { return stops_; }

 private:
  std::int64_t deadline_ns_;
  std::int64_t last_ns_ = 0;
  bool armed_ = false;    // a command arrived and has not been timed out yet
  bool stopped_ = false;
  int stops_ = 0;
};

}  // namespace overwatch::nodes
