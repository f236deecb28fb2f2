#include "overwatch/nodes/behavior/team_monitor.hpp"

#include <algorithm>

namespace overwatch::nodes {

TeamMonitor::TeamMonitor(const std::vector<std::string>& teammates, std::int64_t never_seen_ns,
                         std::int64_t silence_ns)
    : names_(teammates),
      monitors_(teammates.size(), CompanionMonitor(never_seen_ns, silence_ns)),
      reported_lost_(teammates.size(), false) {}

CompanionMonitor* TeamMonitor::Find(std::string_view teammate) {
  const auto it = std::find(names_.begin(), names_.end(), teammate);
  return it == names_.end() ? nullptr : &monitors_[static_cast<std::size_t>(it - names_.begin())];
}

void TeamMonitor::OnLiveliness(std::string_view teammate, int alive_writers) {
  if (CompanionMonitor* m = Find(teammate)) m->OnLiveliness(alive_writers);
}

void TeamMonitor::OnMessage(std::string_view teammate, const protocol::RobotMessage& message) {
  if (CompanionMonitor* m = Find(teammate)) m->OnMessage(message);
}

void TeamMonitor::OnTime(std::int64_t now_ns) {
  for (CompanionMonitor& m : monitors_) m.OnTime(now_ns);
}

void TeamMonitor::OnPresumedLost(std::string_view teammate) {
  if (CompanionMonitor* m = Find(teammate)) m->OnPresumedLost();
}

std::vector<std::string> TeamMonitor::TakeNewlyLost() {
  std::vector<std::string> lost;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (reported_lost_[i] || monitors_[i].status() != CompanionStatus::kLost) continue;
    reported_lost_[i] = true;
    lost.push_back(names_[i]);
  }
  return lost;
}

CompanionStatus TeamMonitor::status(std::string_view teammate) const {
  const auto it = std::find(names_.begin(), names_.end(), teammate);
  return it == names_.end() ? CompanionStatus::kNotSeen
                            : monitors_[static_cast<std::size_t>(it - names_.begin())].status();
}

TeamStatus TeamMonitor::statuses() const {
  TeamStatus out;
  for (std::size_t i = 0; i < names_.size(); ++i) out.emplace(names_[i], monitors_[i].status());
  return out;
}

bool TeamMonitor::all_done() const {
  return std::all_of(monitors_.begin(), monitors_.end(), [](const CompanionMonitor& m) {
    return m.status() == CompanionStatus::kFinished || m.status() == CompanionStatus::kLost;
  });
}

bool TeamMonitor::all_lost() const {
  const auto lost = [](const CompanionMonitor& m) { return m.status() == CompanionStatus::kLost; };
  return !monitors_.empty() && std::all_of(monitors_.begin(), monitors_.end(), lost);
}

std::string TeamMonitor::Summary() const {
  std::string out;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (i) out += ", ";
    out += names_[i] + " " + std::string(to_string(monitors_[i].status()));
  }
  return out.empty() ? "none" : out;
}

}  // namespace overwatch::nodes
