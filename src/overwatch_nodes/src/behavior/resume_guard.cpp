#include "overwatch/nodes/behavior/resume_guard.hpp"

#include <algorithm>
#include <cassert>

namespace overwatch::nodes {

ResumeGuard::ResumeGuard(const ResumeGuardOptions& options, std::vector<std::string> teammates)
    : options_(options) {
  assert(options.settle_ns > 0 && options.deadline_ns > options.settle_ns);
  for (std::string& name : teammates) mates_.push_back({std::move(name)});
}

void ResumeGuard::Start(std::int64_t wall_ns) {
  holding_ = true;
  fixed_ = has_clock_ = false;
  for (Mate& m : mates_) m.has_message = false;
  presumed_lost_.clear();
  start_ns_ = wall_ns;
}

void ResumeGuard::OnClock(std::int64_t sim_ns, std::int64_t wall_ns) {
  if (!holding_ || fixed_) return;
  threshold_ns_ = has_clock_ ? std::max(threshold_ns_, sim_ns) : sim_ns;
  has_clock_ = true;
  fixed_ = wall_ns - start_ns_ >= options_.settle_ns;
}

void ResumeGuard::OnMessage(std::string_view teammate, std::int64_t stamp_ns) {
  if (!holding_) return;
  for (Mate& m : mates_) {
    if (m.name != teammate) continue;
    m.newest_stamp_ns = m.has_message ? std::max(m.newest_stamp_ns, stamp_ns) : stamp_ns;
    m.has_message = true;
  }
}

ResumeVerdict ResumeGuard::End(std::int64_t wall_ns, ResumeVerdict verdict) {
  holding_ = false;
  last_hold_ns_ = wall_ns - start_ns_;
  return verdict;
}

bool ResumeGuard::Resolved(const Mate& mate, const TeamStatus& team) const {
  const auto it = team.find(mate.name);
  return it != team.end() &&
         (it->second == CompanionStatus::kLost || it->second == CompanionStatus::kFinished);
}

bool ResumeGuard::Fresh(const Mate& mate, const TeamStatus& team) const {
  return Resolved(mate, team) ||
         (fixed_ && mate.has_message && mate.newest_stamp_ns >= threshold_ns_);
}

ResumeVerdict ResumeGuard::Poll(std::int64_t wall_ns, const TeamStatus& team) {
  if (!holding_) return ResumeVerdict::kNotHolding;
  const auto resolved = [&](const Mate& m) { return Resolved(m, team); };
  const auto fresh = [&](const Mate& m) { return Fresh(m, team); };
  if (!mates_.empty() && std::all_of(mates_.begin(), mates_.end(), resolved)) {
    return End(wall_ns, ResumeVerdict::kResume);
  }
  if (fixed_ && std::all_of(mates_.begin(), mates_.end(), fresh)) {
    return End(wall_ns, ResumeVerdict::kResume);
  }
  if (wall_ns - start_ns_ < options_.deadline_ns) return ResumeVerdict::kHold;
  for (const Mate& m : mates_) {
    if (!fresh(m)) presumed_lost_.push_back(m.name);
  }
  return End(wall_ns, ResumeVerdict::kPresumeLost);
}

}  // namespace overwatch::nodes
