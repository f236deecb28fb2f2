#pragma once
// The pair's role and hand-off logic (ARL-MR-589 Figure 1 and 3.4), free of timing and I/O.
//
// Turn counter: turn 0 is the START hand-off; every completed bound adds one. The mover, stopped
// in position, issues WATCHING <turn+1>. A watcher takes the move only on a companion WATCHING
// whose turn is newer than any turn it has acted on or issued, and then announces MOVING <turn>.
// So stale, duplicated or re-announced messages can never make a watcher move, and a watcher
// never moves on its own. The only other way out of WATCH is the companion's STOPPED (it has
// ended; this robot then finishes alone, role kSolo).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace overwatch::behavior {

enum class Role : std::uint8_t {
  kUndecided,  // START: waiting for the pair's ranges or the companion's role
  kMover,      // bounding in turn()
  kWatcher,    // watching; moves only on a newer companion WATCHING or on STOPPED
  kSolo,       // the companion has ended; bounding alone to the endpoint
  kDone,       // this robot has ended
};
std::string_view to_string(Role r);

class Coordinator {
 public:
  // Precondition: the names differ. tie_tolerance_m >= 0 (see ChooseStartRole).
  Coordinator(std::string self_name, std::string companion_name, double tie_tolerance_m);

  Role role() const { return role_; }
  // The newest turn acted on or issued; -1 before any.
  int turn() const { return turn_; }
  bool companion_stopped() const { return companion_stopped_; }
  // True once the companion announced a post-START state (it can no longer be choosing roles).
  bool companion_past_start() const { return companion_past_start_; }

  // START: this robot's range estimate, or nullopt for "beacon not found". The first call freezes
  // the value that is announced and used for the role choice; later calls are ignored.
  void SetOwnStartRange(std::optional<double> range_m);
  bool own_start_range_set() const { return own_range_set_; }
  std::optional<double> own_start_range() const { return own_range_; }

  // Companion messages, already de-duplicated. Each may change role().
  void OnCompanionReady(std::optional<double> range_m);
  void OnCompanionWatching(int turn);
  void OnCompanionMoving(int turn);
  void OnCompanionStopped();

  // The mover is stopped in position: becomes the watcher and returns the turn to announce in
  // WATCHING. Solo robots stay solo and get nullopt (nobody to hand off to).
  // Precondition: role() is kMover or kSolo.
  std::optional<int> FinishBound();
  // This robot has reached the endpoint.
  void FinishMission();

  // The state message this robot re-announces in its current role (READY [<range_m>] /
  // MOVING <turn> / WATCHING <turn> / STOPPED), as protocol text. Empty in START until
  // SetOwnStartRange was called: a READY must never go out before the range it carries is frozen.
  std::optional<std::string> StandingText() const;

 private:
  void DecideFromRanges();
  void BecomeMover(int turn);
  void BecomeWatcher(int turn);

  std::string self_;
  std::string companion_;
  double tie_tolerance_m_;
  Role role_ = Role::kUndecided;
  int turn_ = -1;
  bool own_range_set_ = false;
  std::optional<double> own_range_;
  bool companion_ready_ = false;
  std::optional<double> companion_range_;
  bool companion_stopped_ = false;
  bool companion_past_start_ = false;
};

}  // namespace overwatch::behavior
