#include "overwatch/nodes/behavior/command_heartbeat.hpp"

#include <cassert>

namespace overwatch::nodes {

CommandHeartbeat::CommandHeartbeat(std::int64_t period_ns, std::int64_t clock_stale_ns,
                                   std::int64_t freeze_gap_ns, const ResumeGuard& hold)
    : period_ns_(period_ns), clock_stale_ns_(clock_stale_ns), freeze_gap_ns_(freeze_gap_ns),
      hold_(hold) {
  assert(period_ns > 0 && clock_stale_ns > 0 && freeze_gap_ns > 0);
}

bool CommandHeartbeat::OnLoop(std::int64_t now_ns) {
  const bool gap = has_loop_ && now_ns - loop_ns_ > freeze_gap_ns_;
  loop_ns_ = now_ns;
  has_loop_ = true;
  if (gap) {
    commands_old_ = true;
    published_ns_ = now_ns - period_ns_;  // the stop goes out at once
  }
  return gap;
}

Repeat CommandHeartbeat::Due(std::int64_t now_ns) const {
  if (!has_clock_ || now_ns - published_ns_ < period_ns_) return Repeat::kNothing;
  const bool stop = clock_stale(now_ns) || hold_.holding() || commands_old_;
  return stop ? Repeat::kStop : Repeat::kLastCommands;
}

}  // namespace overwatch::nodes
