#include "overwatch/core/behavior/coordinator.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

#include "overwatch/core/behavior/role_choice.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::behavior {
namespace {

std::vector<std::string> One(std::string name) { return {std::move(name)}; }

}  // namespace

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

Coordinator::Coordinator(std::string self_name, std::vector<std::string> teammates,
                         double tie_tolerance_m)
    : self_(std::move(self_name)), tie_tolerance_m_(tie_tolerance_m) {
  assert(!teammates.empty() && teammates.size() <= 4);
  assert(tie_tolerance_m_ >= 0);
  for (std::string& name : teammates) {
    assert(name != self_ && !Find(name));
    Mate mate;
    mate.name = std::move(name);
    teammates_.push_back(std::move(mate));
  }
}

Coordinator::Coordinator(std::string self_name, std::string companion_name,
                         double tie_tolerance_m)
    : Coordinator(std::move(self_name), One(std::move(companion_name)), tie_tolerance_m) {}

Coordinator::Mate* Coordinator::Find(std::string_view name) {
  for (Mate& mate : teammates_) {
    if (mate.name == name) return &mate;
  }
  return nullptr;
}

const Coordinator::Mate* Coordinator::Find(std::string_view name) const {
  return const_cast<Coordinator*>(this)->Find(name);
}

bool Coordinator::Active(std::string_view name) const {
  if (name == self_) return role_ != Role::kDone;
  const Mate* mate = Find(name);
  return mate && !mate->lost && !mate->stopped;
}

bool Coordinator::AnyActiveMate() const {
  return std::any_of(teammates_.begin(), teammates_.end(),
                     [](const Mate& m) { return !m.lost && !m.stopped; });
}

bool Coordinator::team_past_start() const {
  return std::all_of(teammates_.begin(), teammates_.end(),
                     [](const Mate& m) { return m.lost || m.past_start; });
}

bool Coordinator::alone() const {
  return std::all_of(teammates_.begin(), teammates_.end(), [](const Mate& m) { return m.lost; });
}

bool Coordinator::AnyMateWithoutRange() const {
  return std::any_of(teammates_.begin(), teammates_.end(), [](const Mate& m) {
    return !m.lost && !m.stopped && (m.ready || m.past_start) && !m.range;
  });
}

bool Coordinator::teammate_stopped(std::string_view name) const {
  const Mate* mate = Find(name);
  return mate && mate->stopped;
}

void Coordinator::SetOwnStartRange(std::optional<double> range_m) {
  if (own_range_set_) return;
  own_range_set_ = true;
  own_range_ = range_m;
  if (!own_current_range_) own_current_range_ = range_m;
  DecideFromRanges();
}

void Coordinator::OnReady(std::string_view from, std::optional<double> range_m) {
  Mate* mate = Find(from);
  if (!mate) return;
  if (range_m) mate->range = range_m;
  if (role_ != Role::kUndecided || mate->ready) return;
  mate->ready = true;
  mate->start_range = range_m;
  mate->range = range_m;
  DecideFromRanges();
}

void Coordinator::DecideFromRanges() {
  if (role_ != Role::kUndecided || !own_range_set_) return;
  std::vector<Candidate> candidates{{self_, own_range_}};
  for (const Mate& mate : teammates_) {
    if (mate.ready) {
      candidates.push_back({mate.name, mate.start_range});
    } else if (!mate.lost) {
      return;  // a live teammate's START range is still missing
    }
  }
  const std::string first(Farthest(candidates, tie_tolerance_m_));
  if (first == self_) {
    BecomeMover(0);
  } else {
    BecomeWatcher(0, first);
  }
  CheckHolder();  // the first mover may be lost already
}

void Coordinator::OnWatching(std::string_view from, int turn,
                             const std::optional<std::string>& next, std::int64_t stamp_ns) {
  Mate* mate = Find(from);
  if (!mate) return;
  mate->past_start = true;
  if (stamp_ns > loss_ns_) mate->watching_since_loss = true;
  if (next) {
    TakeHandOff(turn, *next);
  } else if (pair()) {
    TakeHandOff(turn, self_);  // the pair's implied hand-off
  }
  CheckHolder();
}

void Coordinator::TakeHandOff(int turn, const std::string& next) {
  if (next == self_) {
    // START: a teammate settled this robot's move. WATCH: only a newer turn counts.
    if (role_ == Role::kUndecided || (role_ == Role::kWatcher && turn > turn_)) {
      BecomeMover(std::max(turn, turn_));
    }
    return;
  }
  const bool newer = turn > turn_;
  switch (role_) {
    case Role::kUndecided:
      BecomeWatcher(std::max(turn, turn_), next);
      break;
    case Role::kWatcher:
    case Role::kMover:  // a newer turn is another robot's: this robot's move is over
      if (newer) BecomeWatcher(turn, next);
      break;
    case Role::kSolo:
    case Role::kDone:
      break;
  }
}

void Coordinator::OnMoving(std::string_view from, int turn) {
  Mate* mate = Find(from);
  if (!mate) return;
  mate->past_start = true;
  switch (role_) {
    case Role::kUndecided:
      BecomeWatcher(std::max(turn, turn_), std::string(from));
      break;
    case Role::kWatcher:
      if (turn >= turn_) holder_ = std::string(from);
      turn_ = std::max(turn_, turn);
      break;
    case Role::kMover:
      // Both claim the move: yield to a newer turn, and on the same turn the later name yields.
      if (turn > turn_ || (turn == turn_ && from < self_)) BecomeWatcher(turn, std::string(from));
      break;
    case Role::kSolo:
    case Role::kDone:
      break;
  }
  CheckHolder();
}

void Coordinator::OnStopped(std::string_view from, std::optional<int> turn,
                            const std::optional<std::string>& next) {
  Mate* mate = Find(from);
  if (!mate) return;
  mate->past_start = true;
  mate->stopped = true;
  if (turn && next) TakeHandOff(*turn, *next);
  if (!AnyActiveMate() && (role_ == Role::kUndecided || role_ == Role::kWatcher)) {
    role_ = Role::kSolo;
  }
  CheckHolder();
}

void Coordinator::OnTeammateLost(std::string_view name, std::int64_t now_ns) {
  Mate* mate = Find(name);
  if (!mate || mate->lost) return;
  mate->lost = true;
  loss_ns_ = std::max(loss_ns_, now_ns);
  for (Mate& m : teammates_) m.watching_since_loss = false;
  if (alone()) return;  // nobody to go on with: the caller stops
  DecideFromRanges();
  if (!AnyActiveMate() && (role_ == Role::kUndecided || role_ == Role::kWatcher)) {
    role_ = Role::kSolo;
  }
  CheckHolder();
}

std::optional<std::string> Coordinator::PickNext(bool include_self) const {
  std::vector<Candidate> candidates;
  if (include_self) candidates.push_back({self_, own_current_range_});
  for (const Mate& mate : teammates_) {
    if (!mate.lost && !mate.stopped) candidates.push_back({mate.name, mate.range});
  }
  if (candidates.empty()) return std::nullopt;
  return std::string(Farthest(candidates, tie_tolerance_m_));
}

void Coordinator::CheckHolder() {
  if (pair() || role_ != Role::kWatcher || !holder_ || Active(*holder_)) return;
  // The newest turn's holder is gone without handing on. Only the first live name decides, and
  // only once every other live teammate has said since the loss that it is watching.
  for (const Mate& mate : teammates_) {
    if (mate.lost || mate.stopped) continue;
    if (mate.name < self_ || !mate.watching_since_loss) return;
  }
  const std::optional<std::string> next = PickNext(true);
  if (!next) return;
  if (*next == self_) {
    BecomeMover(turn_ + 1);
  } else {
    BecomeWatcher(turn_ + 1, *next);
  }
}

std::optional<int> Coordinator::FinishBound() {
  assert(role_ == Role::kMover || role_ == Role::kSolo);
  if (role_ != Role::kMover) return std::nullopt;
  const std::optional<std::string> next = PickNext(false);
  if (!next) {
    role_ = Role::kSolo;
    return std::nullopt;
  }
  BecomeWatcher(turn_ + 1, next);
  return turn_;
}

void Coordinator::FinishMission() {
  if (role_ == Role::kMover && !pair()) {
    end_next_ = PickNext(false);
    if (end_next_) end_turn_ = turn_ + 1;
  }
  role_ = Role::kDone;
}

void Coordinator::BecomeMover(int turn) {
  role_ = Role::kMover;
  turn_ = turn;
  holder_ = self_;
}

void Coordinator::BecomeWatcher(int turn, std::optional<std::string> holder) {
  role_ = Role::kWatcher;
  turn_ = turn;
  holder_ = std::move(holder);
}

std::optional<std::string> Coordinator::StandingText() const {
  using protocol::FormatHandOff;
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
      if (pair() || !holder_) return FormatMessage(MessageType::kWatching, turn);
      return FormatHandOff(MessageType::kWatching, turn, *holder_);
    case Role::kDone:
      if (end_turn_ && end_next_) return FormatHandOff(MessageType::kStopped, *end_turn_, *end_next_);
      return FormatMessage(MessageType::kStopped);
  }
  return std::nullopt;
}

}  // namespace overwatch::behavior
