#pragma once
// BoundForward (ARL-MR-589 3.3.6, Figure 2): one bound as a tick-driven sub-machine.
//   set-up:  MoveIntoOpen -> OrientVehicle (toward the endpoint) -> scan for cover
//   (no endpoint estimate yet: search first, sweeping both cameras and, after a fruitless
//   sweep, driving a short way toward the freest direction the sonar shows)
//   wall found:  MoveToWall (goal refined by camera 1 on the way) -> RotateIntoWall
//   no wall:     MoveToWaypoint (ends the mission for this robot; arriving on a teammate's
//                estimate without an own sighting searches there first)
//   stuck (no progress while driving, recovery.hpp): BackOff, then the set-up again from the
//   new pose (from OrientVehicle when MoveIntoOpen was what got stuck), at most kMaxRecoveries
//   times per bound, then kProblem
// Camera 0 keeps its eyes on the waypoint throughout; camera 1 is used only to scan for cover
// and to watch the chosen wall. A solo bound (companion ended) skips the scan.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "overwatch/core/behavior/bound_phase.hpp"
#include "overwatch/core/behavior/cover_choice.hpp"
#include "overwatch/core/behavior/eyes.hpp"
#include "overwatch/core/behavior/move_into_open.hpp"
#include "overwatch/core/behavior/move_to_wall.hpp"
#include "overwatch/core/behavior/move_to_waypoint.hpp"
#include "overwatch/core/behavior/orient_vehicle.hpp"
#include "overwatch/core/behavior/recovery.hpp"
#include "overwatch/core/behavior/rotate_into_wall.hpp"

namespace overwatch::behavior {

class TeamCover;

// The seed's CompletedMove split by where the move ended, and ProblemDetected.
enum class BoundOutcome : std::uint8_t { kRunning, kReachedCover, kReachedEndpoint, kProblem };
std::string_view to_string(BoundOutcome o);

struct BoundStep {
  Twist2D cmd;
  std::array<double, robot::kNumCameras> pan_rad{};
  std::array<bool, robot::kNumCameras> want_frames{true, false};
  BoundOutcome outcome = BoundOutcome::kRunning;
};

struct BoundRequest {
  bool solo = false;  // no watcher any more: straight to the endpoint
  // Side for the final approach when the companion's position is unknown (see ApproachSide).
  WayPointSide fallback_side = WayPointSide::kLeft;
  std::size_t team_size = 2;  // 3 and more park at END spots (end_slots.hpp)
};

// The final approach passes the beacon on the side away from the companion: companion left of
// the line to the endpoint -> keep the beacon on the left (park right of it), and vice versa.
// Without a companion position or an endpoint estimate: fallback.
WayPointSide ApproachSide(const WorldModel& world, WayPointSide fallback);

class BoundForward {
 public:
  static constexpr double kScanTimeoutS = 5.0;
  static constexpr int kMaxRelocations = 6;  // searches that move the robot, then kProblem
  static constexpr double kRelocateM = 1.5;
  static constexpr int kMaxRecoveries = 3;

  // team: the team's shared cover (not owned, may be null: no sharing); the scan's pieces go to
  // it, and its fused segments are candidates for the next cover with the scan's own.
  explicit BoundForward(const BehaviorOptions& options, TeamCover* team = nullptr);

  void Start(const BoundRequest& request, const WorldModel& world);
  BoundStep Step(const DriveContext& ctx);
  // DANGER: cut the cover scan short and go with what has been seen.
  void Hurry() { hurry_ = true; }

  BoundPhase phase() const { return phase_; }
  const std::optional<CoverGoal>& cover() const { return cover_; }
  int bounds_scanned_walls() const { return static_cast<int>(walls_.size()); }
  // The trace of the cover choice made since the last call (one per FinishScan), if any.
  std::optional<CoverChoiceTrace> TakeCoverChoice() { return std::exchange(choice_trace_, {}); }

 private:
  RoutineStep StepPhase(const DriveContext& ctx);
  RoutineStep StepSearch(const DriveContext& ctx);
  RoutineStep StepRecover(const DriveContext& ctx);
  // A driving phase's step: kRecover instead when the robot is stuck.
  RoutineStep Watched(const RoutineStep& step, const WorldModel& world);
  void StartRelocation(const WorldModel& world);
  void Enter(BoundPhase phase, const WorldModel& world);
  // A team's END spot (end_slots.hpp), or empty for a pair.
  std::optional<EndSpot> TeamEndSpot(const WorldModel& world) const;
  void CollectScan(const WorldModel& world);
  void FinishScan(const WorldModel& world);
  void RefineCover(const WorldModel& world);
  std::array<double, robot::kNumCameras> ScanPans(const WorldModel& world) const;
  std::array<double, robot::kNumCameras> Pans(const WorldModel& world) const;

  BehaviorOptions options_;
  TeamCover* team_;
  BoundRequest request_;
  BoundPhase phase_ = BoundPhase::kFinished;
  BoundOutcome outcome_ = BoundOutcome::kRunning;
  bool hurry_ = false;
  MoveIntoOpen into_open_;
  OrientVehicle orient_;
  MoveToWall to_wall_;
  RotateIntoWall rotate_;
  StuckMonitor stuck_;
  BackOff back_off_;
  BoundPhase stuck_in_ = BoundPhase::kFinished;  // the phase the last recovery started from
  int recoveries_ = 0;
  MoveToWaypoint to_waypoint_;
  BeaconSearch search_;
  std::array<double, robot::kNumCameras> search_pans_{};
  int search_sweeps_seen_ = 0;
  int relocations_ = 0;
  bool relocating_ = false;
  // The search verifies a borrowed endpoint estimate (WorldModel::endpoint_borrowed) at the
  // end of the MoveToWaypoint on it: it ends on an own sighting only.
  bool confirming_ = false;
  Eigen::Vector2d relocate_from_ = Eigen::Vector2d::Zero();
  OrientVehicle relocate_turn_;
  bool relocate_turned_ = false;
  std::int64_t phase_start_ns_ = 0;
  std::array<bool, robot::kNumCameras> scanned_{};
  std::vector<WallSegment> walls_;
  std::optional<CoverGoal> cover_;
  std::optional<CoverChoiceTrace> choice_trace_;
};

}  // namespace overwatch::behavior
