#include "overwatch/nodes/bridge/command_watchdog.hpp"

#include <cassert>

namespace overwatch::nodes {

CommandWatchdog::CommandWatchdog(std::int64_t deadline_ns) : deadline_ns_(deadline_ns) {
  assert(deadline_ns > 0);
}

void CommandWatchdog::OnCommand(std::int64_t now_ns) {
  last_ns_ = now_ns;
  armed_ = true;
  stopped_ = false;
}

bool CommandWatchdog::StopDue(std::int64_t now_ns) {
  if (!armed_ || now_ns - last_ns_ < deadline_ns_) return false;
  armed_ = false;
  stopped_ = true;
  ++stops_;
  return true;
}

}  // namespace overwatch::nodes
