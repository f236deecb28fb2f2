#pragma once
// What the behavior node re-publishes between its ticks (docs/deployment.md, "Safety"), in wall
// time (nanoseconds of a monotonic clock, passed in): a tick's commands are the behavior's
// answer to what it saw at that sim time, so they are repeated (every `period`, to keep the
// bridge's command deadline from firing) only while sim time still reaches the node. Once no
// clock sample has arrived for `clock_stale`, the node repeats a stop instead: a robot whose
// clock is cut off (its network down, the world frozen) must not drive on blind on a command
// nobody is re-deciding. The ticks' own commands resume with the clock.
// Resume hold: when the node's own loop has not run for longer than `freeze_gap` (the process
// was frozen or starved), everything it knows is that old, its teammates' liveliness included.
// OnLoop reports that gap; the node then starts the hold of its ResumeGuard, which owns it (and
// ends it on fresh evidence about every teammate). The heartbeat only asks the guard: while it
// holds, a stop is due at once and repeated, and after that until a tick has published new
// commands (OnTick): the commands from before the gap are never repeated.
#include <cstdint>
#include <limits>

#include "overwatch/nodes/behavior/resume_guard.hpp"

namespace overwatch::nodes {

enum class Repeat : std::uint8_t { kNothing, kLastCommands, kStop };

class CommandHeartbeat {
 public:
  // period_ns, clock_stale_ns, freeze_gap_ns > 0. hold: borrowed, must outlive this.
  CommandHeartbeat(std::int64_t period_ns, std::int64_t clock_stale_ns, std::int64_t freeze_gap_ns,
                   const ResumeGuard& hold);

  void OnClockSample(std::int64_t now_ns) { clock_ns_ = now_ns; has_clock_ = true; }
  void OnPublished(std::int64_t now_ns) { published_ns_ = now_ns; }
  // A behavior tick's commands were published: they are current.
  void OnTick() { commands_old_ = false; }
  // The node's loop runs at now_ns (call it more than once per loop iteration: before and after
  // anything that may block); returns true when this call ends a gap longer than freeze_gap:
  // the caller starts the guard's hold (ResumeGuard::Start), and a stop is due at once.
  bool OnLoop(std::int64_t now_ns);
  // What to publish now: nothing before the first clock sample or within `period` of the last
  // publication, else the last commands, or a stop when the clock is stale, while the guard
  // holds, or when no tick has published since the gap.
  Repeat Due(std::int64_t now_ns) const;
  // The earliest wall time at which Due can return something else than kNothing (for callers
  // that sleep until then); the largest int64 before the first clock sample (never).
  std::int64_t next_due_ns() const {
    return has_clock_ ? published_ns_ + period_ns_ : std::numeric_limits<std::int64_t>::max();
  }
  bool clock_stale(std::int64_t now_ns) const {
    return has_clock_ && now_ns - clock_ns_ >= clock_stale_ns_;
  }

 private:
  std::int64_t period_ns_, clock_stale_ns_, freeze_gap_ns_;
  const ResumeGuard& hold_;
  std::int64_t clock_ns_ = 0, published_ns_ = 0, loop_ns_ = 0;
  bool has_clock_ = false, has_loop_ = false, commands_old_ = false;
};

}  // namespace overwatch::nodes
