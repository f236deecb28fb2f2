#pragma once
// The team's role and hand-off logic (ARL-MR-589 Figure 1 and 3.4, generalised from the pair to
// 2..5 robots), free of timing and I/O. docs/protocol.md has the message sequence.
//
// Turn counter: turn 0 is the START hand-off; every completed bound adds one. Each turn has one
// holder, the one robot allowed to move in it:
// - START: every robot announces READY <range>; once it holds every live teammate's READY, each
//   robot computes the same first mover (Farthest(), role_choice.hpp) and holds or watches turn 0.
// - The mover, stopped in position, hands turn+1 to the teammate farthest behind (by the ranges
//   they report) and names it: WATCHING <turn+1> <next> (a pair omits the name: it is implied).
//   Reaching the endpoint, it hands off the same way with STOPPED <turn+1> <next>.
// - A watcher takes the move only on a hand-off that names it, for a turn newer than any turn it
//   has acted on, issued or seen. Only the holder of turn t issues turn t+1, so at most one name
//   is ever issued per turn, and stale, duplicated or re-announced messages can never make a
//   second robot move; a lost hand-off is re-announced (a delay at worst).
// - Losing a teammate (3+ robots): it leaves the order. If it held the newest turn, the live
//   robot with the first name (the decider) reissues the next turn once every other live
//   teammate has sent a WATCHING stamped after the loss was seen (so none of them is moving on a
//   hand-off the decider missed); the others only wait. Assumes a lost robot's last messages
//   arrive, if at all, before anyone sees it lost (delivery takes milliseconds, the liveliness
//   lease seconds). A pair cannot go on: see alone().
// - The only other way out of WATCH is when no live teammate is left bounding (all ended):
//   role kSolo, finishing alone.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace overwatch::behavior {

enum class Role : std::uint8_t {
  kUndecided,  // START: waiting for the team's ranges or a teammate's role
  kMover,      // bounding in turn()
  kWatcher,    // watching; moves only on a newer hand-off naming it, or when left alone
  kSolo,       // every live teammate has ended; bounding alone to the endpoint
  kDone,       // this robot has ended
};
std::string_view to_string(Role r);

class Coordinator {
 public:
  // Preconditions: 1 to 4 teammates, distinct, none named self_name; tie_tolerance_m >= 0.
  Coordinator(std::string self_name, std::vector<std::string> teammates, double tie_tolerance_m);
  // A pair: one teammate.
  Coordinator(std::string self_name, std::string companion_name, double tie_tolerance_m);

  Role role() const { return role_; }
  // The newest turn acted on, issued or seen; -1 before any.
  int turn() const { return turn_; }
  // The robot holding turn(), when known.
  const std::optional<std::string>& holder() const { return holder_; }
  // True once every live teammate announced a post-START state (none is choosing roles, so
  // position reports cannot be taken for START ranges).
  bool team_past_start() const;
  // True when a teammate was lost and no live teammate is left (a pair's survivor: it stops).
  bool alone() const;
  bool teammate_stopped(std::string_view name) const;
  // True when an active teammate (neither lost nor stopped) has announced itself (its START
  // READY or a post-START state) but never a range to the endpoint: it has not found the beacon,
  // and this robot's ENDPOINT can give it one.
  bool AnyMateWithoutRange() const;

  // START: this robot's range estimate, or nullopt for "beacon not found". The first call freezes
  // the value that is announced and used for the role choice; later calls are ignored.
  void SetOwnStartRange(std::optional<double> range_m);
  bool own_start_range_set() const { return own_range_set_; }
  std::optional<double> own_start_range() const { return own_range_; }
  // This robot's current range to the endpoint (for the decider's reassignment).
  void SetOwnRange(std::optional<double> range_m) { own_current_range_ = range_m; }

  // Teammate messages, already de-duplicated, from a teammate's line. Each may change role().
  // A READY is the START range the first time, then the teammate's position report.
  void OnReady(std::string_view from, std::optional<double> range_m);
  // WATCHING <turn> [<next>]; next empty: the pair's implied hand-off to this robot (ignored as a
  // hand-off in a larger team). stamp_ns: the sender's stamp, on the clock of OnTeammateLost.
  void OnWatching(std::string_view from, int turn, const std::optional<std::string>& next,
                  std::int64_t stamp_ns);
  void OnMoving(std::string_view from, int turn);
  // STOPPED [<turn> <next>]: the teammate ended, handing turn to next when given.
  void OnStopped(std::string_view from, std::optional<int> turn,
                 const std::optional<std::string>& next);
  // The teammate is gone (DDS liveliness lost, or a test hook silencing it), seen at now_ns.
  void OnTeammateLost(std::string_view name, std::int64_t now_ns);

  // Pair shorthands (the companion is the one teammate).
  void OnCompanionReady(std::optional<double> r) { OnReady(teammates_.front().name, r); }
  void OnCompanionWatching(int turn) {
    OnWatching(teammates_.front().name, turn, std::nullopt, 0);
  }
  void OnCompanionMoving(int turn) { OnMoving(teammates_.front().name, turn); }
  void OnCompanionStopped() { OnStopped(teammates_.front().name, std::nullopt, std::nullopt); }

  // The mover is stopped in position: becomes a watcher and returns the turn it handed off
  // (holder() names the next mover). Solo robots stay solo and get nullopt.
  // Precondition: role() is kMover or kSolo.
  std::optional<int> FinishBound();
  // This robot has reached the endpoint; a mover hands its next turn on (see StandingText).
  void FinishMission();

  // The state message this robot re-announces in its current role (READY [<range_m>] /
  // MOVING <turn> / WATCHING <turn> [<next>] / STOPPED [<turn> <next>]), as protocol text.
  // Empty in START until SetOwnStartRange was called: a READY must never go out before the range
  // it carries is frozen.
  std::optional<std::string> StandingText() const;

 private:
  struct Mate {
    std::string name;
    bool ready = false;                 // its START READY heard
    std::optional<double> start_range;  // ... and what it said
    std::optional<double> range;        // its newest reported range
    bool past_start = false;
    bool stopped = false;
    bool lost = false;
    bool watching_since_loss = false;  // re-announced WATCHING since the newest loss
  };
  Mate* Find(std::string_view name);
  const Mate* Find(std::string_view name) const;
  bool Active(std::string_view name) const;  // self or a teammate neither lost nor stopped
  bool AnyActiveMate() const;
  bool pair() const { return teammates_.size() == 1; }

  void DecideFromRanges();
  void TakeHandOff(int turn, const std::string& next);
  std::optional<std::string> PickNext(bool include_self) const;
  void CheckHolder();
  void BecomeMover(int turn);
  void BecomeWatcher(int turn, std::optional<std::string> holder);

  std::string self_;
  std::vector<Mate> teammates_;
  double tie_tolerance_m_;
  Role role_ = Role::kUndecided;
  int turn_ = -1;
  std::optional<std::string> holder_;
  bool own_range_set_ = false;
  std::optional<double> own_range_;
  std::optional<double> own_current_range_;
  std::int64_t loss_ns_ = 0;  // when the newest loss was seen
  std::optional<int> end_turn_;  // FinishMission's hand-off
  std::optional<std::string> end_next_;
};

}  // namespace overwatch::behavior
