#pragma once
// What a behavior node knows about each of its teammates: one CompanionMonitor per teammate
// (each fed from that teammate's own message line: its writers' liveliness and its messages),
// and which of them the behavior has been told are gone.
//
// A teammate leaves the team once (TakeNewlyLost reports it the first time its status becomes
// kLost): the coordinator's order skips it for the rest of the run, even if its line comes back
// (a restarted behavior starts a new mission in START, which this team cannot take back in).
// The end rules (BehaviorDriver) read the current statuses: all_done() (every teammate
// finished or lost) and all_lost() (nobody left to go on with).
// Names not in the team are ignored.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/nodes/behavior/companion_monitor.hpp"

namespace overwatch::nodes {

// Each teammate's status, by name.
using TeamStatus = std::map<std::string, CompanionStatus, std::less<>>;

class TeamMonitor {
 public:
  // never_seen_ns, silence_ns > 0 (asserted), as CompanionMonitor's; teammates distinct.
  TeamMonitor(const std::vector<std::string>& teammates, std::int64_t never_seen_ns,
              std::int64_t silence_ns);

  void OnLiveliness(std::string_view teammate, int alive_writers);
  void OnMessage(std::string_view teammate, const protocol::RobotMessage& message);
  // Sim time now_ns (non-decreasing), for every teammate (CompanionMonitor::OnTime).
  void OnTime(std::int64_t now_ns);
  void OnPresumedLost(std::string_view teammate);

  // Teammates whose status became kLost since the previous call, each once per run, in team
  // order.
  std::vector<std::string> TakeNewlyLost();

  const std::vector<std::string>& names() const { return names_; }
  CompanionStatus status(std::string_view teammate) const;  // kNotSeen for a stranger
  TeamStatus statuses() const;
  bool all_done() const;  // every teammate kFinished or kLost
  bool all_lost() const;  // every teammate kLost (false with no teammates)
  // "r5 ALIVE, r6 LOST" (team order).
  std::string Summary() const;

 private:
  CompanionMonitor* Find(std::string_view teammate);

  std::vector<std::string> names_;
  std::vector<CompanionMonitor> monitors_;  // by index of names_
  std::vector<bool> reported_lost_;
};

}  // namespace overwatch::nodes
