#pragma once
// When a behavior node that was not running (frozen, starved: CommandHeartbeat's gap) may tick
// its behavior again. The guard owns that hold: CommandHeartbeat asks holding() and repeats a
// stop meanwhile. Everything the node knew when it stopped is old, its teammates' liveliness
// included, and DDS reports a teammate that left meanwhile only when it gets to it (measured:
// sometimes more than one lease after the resume). So it holds (no ticks, a stop repeated)
// until it has FRESH evidence about EVERY teammate, each one of:
//   - its status is kLost or kFinished (DDS reported its writer's liveliness lost, the monitor
//     judged it silent, or it said STOPPED);
//   - a message from it stamped (sim time) at or after the resume threshold: the newest
//     rt/clock stamp the node has taken when it takes the first clock sample at least `settle`
//     of wall time after the resume. By then what DDS had queued during the gap has been
//     delivered (a burst: milliseconds), so that stamp is not older than the sim time of the
//     resume, and a message stamped after it was sent after the resume.
// Every teammate kLost or kFinished ends the hold at once (the tick then ends the node or
// finishes); otherwise the threshold must be fixed (with no teammates, that clock sample is all
// the evidence: sim time reaches the node again).
// Deadline: without all of that `deadline` after the resume, kPresumeLost: the node treats the
// teammates without fresh evidence (presumed_lost()) as lost (the safe side;
// CompanionMonitor::OnPresumedLost: if they had said anything). Limit: an outside writer on a
// teammate's line with a future stamp counts as fresh (as it masks liveliness loss,
// behavior_node.hpp).
// Pure: wall and sim nanoseconds are passed in.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/nodes/behavior/team_monitor.hpp"

namespace overwatch::nodes {

enum class ResumeVerdict : std::uint8_t {
  kNotHolding,   // no hold: tick as usual
  kHold,         // no tick, repeat a stop
  kResume,       // fresh evidence: the hold ends now, tick
  kPresumeLost,  // deadline: the hold ends now, treat presumed_lost() as lost, tick
};

struct ResumeGuardOptions {
  std::int64_t settle_ns = 500'000'000;     // > 0
  std::int64_t deadline_ns = 3'000'000'000; // > settle_ns
};

class ResumeGuard {
 public:
  // Precondition: 0 < settle_ns < deadline_ns (asserted). teammates: the team (may be empty).
  ResumeGuard(const ResumeGuardOptions& options, std::vector<std::string> teammates);

  // A gap ended at wall_ns: a hold starts (again). Evidence from before is forgotten.
  void Start(std::int64_t wall_ns);
  // A clock sample of sim time sim_ns taken at wall_ns.
  void OnClock(std::int64_t sim_ns, std::int64_t wall_ns);
  // A message on a teammate's line, with its stamp (sender's sim time). Strangers are ignored.
  void OnMessage(std::string_view teammate, std::int64_t stamp_ns);
  // The verdict at wall_ns given the teammates' statuses (a teammate missing from `team` counts
  // as kNotSeen); kResume and kPresumeLost end the hold.
  ResumeVerdict Poll(std::int64_t wall_ns, const TeamStatus& team);

  // True from Start until Poll ends the hold: no ticks, a stop is repeated.
  bool holding() const { return holding_; }
  // The resume threshold (sim ns), once fixed.
  std::optional<std::int64_t> threshold_ns() const {
    return fixed_ ? std::optional<std::int64_t>(threshold_ns_) : std::nullopt;
  }
  // Wall nanoseconds the last ended hold lasted.
  std::int64_t last_hold_ns() const { return last_hold_ns_; }
  // After kPresumeLost: the teammates that had no fresh evidence, in team order.
  const std::vector<std::string>& presumed_lost() const { return presumed_lost_; }

 private:
  struct Mate {
    std::string name;
    bool has_message = false;
    std::int64_t newest_stamp_ns = 0;
  };
  ResumeVerdict End(std::int64_t wall_ns, ResumeVerdict verdict);
  bool Resolved(const Mate& mate, const TeamStatus& team) const;  // kLost or kFinished
  bool Fresh(const Mate& mate, const TeamStatus& team) const;

  ResumeGuardOptions options_;
  std::vector<Mate> mates_;
  bool holding_ = false, fixed_ = false, has_clock_ = false;
  std::int64_t start_ns_ = 0, threshold_ns_ = 0, last_hold_ns_ = 0;
  std::vector<std::string> presumed_lost_;
};

}  // namespace overwatch::nodes
