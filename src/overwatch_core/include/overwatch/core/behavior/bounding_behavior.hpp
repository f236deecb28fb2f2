#pragma once
// The BoundingMovement behavior of ARL-MR-589 as a pure tick-driven state machine (Figure 1):
//   START -> BOUND_FORWARD or WATCH  (role by range to the endpoint: the farther robot bounds)
//   BOUND_FORWARD -> WATCH           (in position at a wall: hand-off, WATCHING <turn>)
//   BOUND_FORWARD -> END             (at the endpoint: STOPPED)
//   WATCH -> BOUND_FORWARD           (only on the companion's newer WATCHING, or its STOPPED)
// Step takes everything new since the last call and returns this tick's commands and messages.
// No clock, no sleeps, no I/O: time is Inputs::now_ns. docs/behavior.md has the design.
#include <cstdint>
#include <optional>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/bound_forward.hpp"
#include "overwatch/core/behavior/coordinator.hpp"
#include "overwatch/core/behavior/eyes.hpp"
#include "overwatch/core/behavior/messenger.hpp"
#include "overwatch/core/behavior/team_cover.hpp"
#include "overwatch/core/behavior/watch_eyes.hpp"
#include "overwatch/core/behavior/world_model.hpp"

namespace overwatch::behavior {

class BoundingBehavior {
 public:
  // Throws std::invalid_argument (naming the field) when options are invalid.
  explicit BoundingBehavior(const BehaviorOptions& options);
  BoundingBehavior(const BoundingBehavior&) = delete;
  BoundingBehavior& operator=(const BoundingBehavior&) = delete;

  Outputs Step(const Inputs& inputs);

  State state() const { return state_; }
  const Coordinator& coordinator() const { return coordinator_; }
  const WorldModel& world() const { return world_; }
  BoundPhase bound_phase() const { return bound_.phase(); }
  const std::optional<CoverGoal>& cover() const { return bound_.cover(); }
  bool danger_active() const;
  const Messenger& messenger() const { return messenger_; }
  const TeamCover& team_cover() const { return team_cover_; }

 private:
  // After a bound: hold still, then hand off (or end).
  enum class Stage : std::uint8_t { kBounding, kSettling };

  void HandleMessages(const Inputs& inputs);
  void OnMessage(const Incoming& message);
  void SyncRole();
  void StartBound(bool solo);
  void StepStart(Outputs& out);
  void StepBound(Outputs& out);
  void Settle(Outputs& out);
  void StepWatch(Outputs& out);
  void StepEnd(Outputs& out);
  void Announce();
  DriveContext Drive() const;
  void EyesOnWaypoint(Outputs& out) const;

  static BehaviorOptions Validated(const BehaviorOptions& options);

  BehaviorOptions options_;
  WorldModel world_;
  Messenger messenger_;
  Coordinator coordinator_;
  BeaconSearch search_;
  TeamCover team_cover_;  // before bound_, which points to it
  BoundForward bound_;
  WatchEyes eyes_;
  State state_ = State::kStart;
  State reported_state_ = State::kStart;
  Stage stage_ = Stage::kBounding;
  int bound_turn_ = -1;
  bool bound_reached_endpoint_ = false;
  std::optional<std::int64_t> start_ns_;  // first START tick
  std::optional<std::int64_t> still_since_ns_;
  std::optional<std::int64_t> danger_until_ns_;
  bool position_announced_ = false;  // the position channel has standing texts
};

}  // namespace overwatch::behavior
