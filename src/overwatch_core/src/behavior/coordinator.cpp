#include "overwatch/core/behavior/coordinator.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

#include "overwatch/core/behavior/role_choice.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::behavior {

std::string_view to_string(Role r) {
  switch (r) {
    case Role::kUndecided:
      return "UNDECIDED";
    case Role::kMover:
      return "MOVER";
    case Role::kWatcher:
      return "WATCHER";
    case Role::kSolo:
      return "SOLO";
    case Role::kDone:
      return "DONE";
  }
  return "UNKNOWN";
}

Coordinator::Coordinator(std::string self_name, std::string companion_name, double tie_tolerance_m)
    : self_(std::move(self_name)),
      companion_(std::move(companion_name)),
      tie_tolerance_m_(tie_tolerance_m) {
  assert(self_ != companion_);
  assert(tie_tolerance_m_ >= 0);
}

void Coordinator::SetOwnStartRange(std::optional<double> range_m) {
  if (own_range_set_) return;
  own_range_set_ = true;
  own_range_ = range_m;
  DecideFromRanges();
}

void Coordinator::OnCompanionReady(std::optional<double> range_m) {
  if (role_ != Role::kUndecided || companion_ready_) return;
  companion_ready_ = true;
  companion_range_ = range_m;
  DecideFromRanges();
}

void Coordinator::DecideFromRanges() {
  if (role_ != Role::kUndecided || !own_range_set_ || !companion_ready_) return;
  const StartRole start =
      ChooseStartRole(self_, own_range_, companion_, companion_range_, tie_tolerance_m_);
  if (start == StartRole::kBound) {
    BecomeMover(0);
  } else {
    BecomeWatcher(0);
  }
}

void Coordinator::OnCompanionWatching(int turn) {
  companion_past_start_ = true;
  // START: the companion chose to watch, so this robot bounds. WATCH: only a newer turn counts.
  const bool take_move = role_ == Role::kUndecided || (role_ == Role::kWatcher && turn > turn_);
  if (take_move) BecomeMover(std::max(turn, turn_));
}

void Coordinator::OnCompanionMoving(int turn) {
  companion_past_start_ = true;
  switch (role_) {
    case Role::kUndecided:
      BecomeWatcher(std::max(turn, turn_));
      break;
    case Role::kWatcher:
      turn_ = std::max(turn_, turn);
      break;
    case Role::kMover:
      // Both claim the move: yield to a newer turn, and on the same turn the later name yields.
      if (turn > turn_ || (turn == turn_ && companion_ < self_)) BecomeWatcher(turn);
      break;
    case Role::kSolo:
    case Role::kDone:
      break;
  }
}

void Coordinator::OnCompanionStopped() {
  companion_past_start_ = true;
  companion_stopped_ = true;
  if (role_ == Role::kUndecided || role_ == Role::kWatcher) role_ = Role::kSolo;
}

std::optional<int> Coordinator::FinishBound() {
  assert(role_ == Role::kMover || role_ == Role::kSolo);
  if (role_ != Role::kMover) return std::nullopt;
  if (companion_stopped_) {
    role_ = Role::kSolo;
    return std::nullopt;
  }
  BecomeWatcher(turn_ + 1);
  return turn_;
}

void Coordinator::FinishMission() { role_ = Role::kDone; }

void Coordinator::BecomeMover(int turn) {
  role_ = Role::kMover;
  turn_ = turn;
}

void Coordinator::BecomeWatcher(int turn) {
  role_ = Role::kWatcher;
  turn_ = turn;
}

std::optional<std::string> Coordinator::StandingText() const {
  using protocol::FormatMessage;
  using protocol::MessageType;
  const int turn = std::max(turn_, 0);
  switch (role_) {
    case Role::kUndecided:
      if (!own_range_set_) return std::nullopt;
      return FormatMessage(MessageType::kReady, own_range_);
    case Role::kMover:
    case Role::kSolo:
      return FormatMessage(MessageType::kMoving, turn);
    case Role::kWatcher:
      return FormatMessage(MessageType::kWatching, turn);
    case Role::kDone:
      return FormatMessage(MessageType::kStopped);
  }
  return std::nullopt;
}

}  // namespace overwatch::behavior
