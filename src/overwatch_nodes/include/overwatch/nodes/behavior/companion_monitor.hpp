#pragma once
// What a behavior node knows about one teammate's behavior (TeamMonitor keeps one per teammate;
// "companion" below is that teammate), from DDS liveliness of the
// companion's message writer, from the companion's messages and from how long ago it heard
// from it (sim time, passed in by OnTime):
//
//   kNotSeen  -> kAlive     its message writer became alive, or a message from it arrived
//   kNotSeen  -> kLost      neither within `never_seen` of the first OnTime (it exited before
//                           this node discovered it, or never started)
//   kAlive    -> kFinished  it said STOPPED (it ended the mission normally)
//   kAlive    -> kLost      its writer lost liveliness (process died or hung) without STOPPED;
//                           or, once it has sent a first message, no message from it for
//                           `silence` (it then re-announces its state every second: a
//                           companion whose loop hangs while its DDS threads keep the writer
//                           alive; before its first READY it may be silent for long, searching
//                           for the endpoint); or OnPresumedLost (ResumeGuard's deadline,
//                           once it has sent a message)
//   kLost     -> kAlive     its writers' count rose from 0 again (a restarted companion)
// kFinished is final: a companion that ended and then went away is not lost.
#include <cstdint>
#include <optional>
#include <string_view>

#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::nodes {

enum class CompanionStatus : std::uint8_t { kNotSeen, kAlive, kFinished, kLost };
std::string_view to_string(CompanionStatus status);

class CompanionMonitor {
 public:
  // never_seen_ns, silence_ns > 0 (asserted).
  CompanionMonitor(std::int64_t never_seen_ns, std::int64_t silence_ns);

  // alive_writers: the companion's message writers alive now (EventCounts::alive_writers).
  void OnLiveliness(int alive_writers);
  void OnMessage(const protocol::RobotMessage& message);
  // Sim time now_ns (non-decreasing): messages since the last call were heard now; judges
  // never-seen and silence. The first call is the start.
  void OnTime(std::int64_t now_ns);
  // No fresh word from the companion within ResumeGuard's deadline: a kAlive companion that had
  // sent a message becomes kLost; one that never said anything yet (START) stays as it is.
  void OnPresumedLost();
  CompanionStatus status() const { return status_; }

 private:
  std::int64_t never_seen_ns_, silence_ns_;
  CompanionStatus status_ = CompanionStatus::kNotSeen;
  int alive_writers_ = 0;
  bool heard_ = false;      // a message since the last OnTime
  bool heard_any_ = false;  // a message at all (at an OnTime)
  std::optional<std::int64_t> start_ns_;
  std::int64_t last_heard_ns_ = 0;
};

}  // namespace overwatch::nodes
