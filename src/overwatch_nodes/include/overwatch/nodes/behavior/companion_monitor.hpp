#pragma once
// What a behavior node knows about its companion's behavior, from DDS liveliness of the
// companion's message writer and from the companion's messages.
//
//   kNotSeen  -> kAlive     its message writer became alive
//   kAlive    -> kFinished  it said STOPPED (it ended the mission normally)
//   kAlive    -> kLost      its writer lost liveliness (process died or hung) without STOPPED
//   kLost     -> kAlive     it came back (a restarted companion)
// kFinished is final: a companion that ended and then went away is not lost.
#include <cstdint>
#include <string_view>

#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::nodes {

enum class CompanionStatus : std::uint8_t { kNotSeen, kAlive, kFinished, kLost };
std::string_view to_string(CompanionStatus status);

class CompanionMonitor {
 public:
  // alive_writers: the companion's message writers alive now (EventCounts::alive_writers).
  void OnLiveliness(int alive_writers);
  void OnMessage(const protocol::RobotMessage& message);
  CompanionStatus status() const { return status_; }

 private:
  CompanionStatus status_ = CompanionStatus::kNotSeen;
};

}  // namespace overwatch::nodes
