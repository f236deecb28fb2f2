#pragma once
// The DDS-free core of overwatch_behavior: runs one robot's Controller (the same behavior as
// `overwatch mission`, behavior::MakeBoundingController) on the sim clock, feeding it
// what arrived since the previous tick, and decides when the node ends.
//
// Time: sim nanoseconds from rt/clock, passed to Step. Ticks at exact multiples of the
// behavior period (util::Periodic), as the in-process runner does.
// Teammates: one CompanionMonitor each (TeamMonitor). A teammate judged lost (liveliness lost,
// never seen within companion_timeout_s, silent for companion_silence_s, or presumed lost after
// a freeze) is handed to the behavior once (Inputs::lost_teammates, at the next tick): with 3+
// robots the coordinator's order skips it and the rest go on.
// End rules (docs/deployment.md, "Ending"):
//   kMissionDone   in END and every teammate finished (said STOPPED) or is gone, for linger_s
//   kCompanionLost every teammate was judged lost before this robot reached END (a pair's
//                  survivor; the last of a larger team): the robot stops where it is (it does
//                  not finish alone)
//   kTimedOut      sim time reached max_sim_time_s
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/behavior/controller.hpp"
#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/util/periodic.hpp"
#include "overwatch/nodes/behavior/team_monitor.hpp"
#include "overwatch/nodes/report/behavior_log.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace overwatch::nodes {

struct BehaviorNodeOptions {
  std::string robot;              // e.g. "r4"; a robot name ([a-z][a-z0-9_]{0,15})
  std::vector<std::string> team;  // the teammates, e.g. {"r5", "r6"}: 1 to 4 robot names,
                                  // distinct, not `robot`
  double behavior_hz = 20.0;     // as overwatch mission's TickRates::behavior_hz; [1, 1000]
  double max_sim_time_s = 900.0; // (0, 86400]
  double linger_s = 3.0;         // sim seconds kept in END re-announcing before ending; [0, 60]
  bool use_ladar = false;        // feed LADAR scans to the behavior (mission default: off)
  double companion_timeout_s = 60.0;  // sim seconds from the first step for a teammate to
                                      // be seen at all, else it is lost; [1, 86400]
  double companion_silence_s = 30.0;  // sim seconds without a message from a seen teammate
                                      // (it re-announces every 1 s) before it is lost; [2, 3600]
  // The briefing `overwatch mission` gives from the arena: the endpoint radius of a pair (a team
  // gets behavior::TeamEndpointRadius of it; [0.5, 10]) and the compass direction the beacon
  // faces, in degrees ([-360, 360]; unset: END slots are anchored on the team's start instead).
  double endpoint_radius_m = 1.5;
  std::optional<double> beacon_facing_deg;
  // With the facing: the free wall either side of the beacon (behavior::SideRoom, metres each
  // in [0, 1000] or +inf; launch_sim takes it from `overwatch_world --print-beacon-side-room`).
  // Unlimited when not given, as before the briefing had it.
  behavior::SideRoom beacon_side_room;
  // Shared cover (issue 12 §2, BehaviorOptions::share_cover): the behavior sends its cover
  // sightings and uses its teammates'. Off by default, as `overwatch mission --share-cover`.
  bool share_cover = false;
  // Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

struct DriverStep {
  std::optional<behavior::Outputs> outputs;  // set on a behavior tick: publish these
  std::optional<report::EndReason> end;      // set once: stop the robot and end the node
};

class BehaviorDriver {
 public:
  // Throws std::invalid_argument for invalid options or a null controller.
  BehaviorDriver(const BehaviorNodeOptions& options,
                 std::unique_ptr<behavior::Controller> controller);

  // Samples since the previous tick; for sensors the newest wins.
  void OnSonar(const robot::SonarRing& ring) { pending_.sonar = ring; }
  void OnCompass(double yaw_rad) { pending_.compass_yaw_rad = yaw_rad; }
  void OnOdometry(const Odometry2D& odometry) { pending_.odometry = odometry; }
  // Dropped unless the behavior asked for this camera at its last tick.
  void OnFrame(int camera, robot::CameraFrame frame);
  void OnLadar(robot::LadarScan scan);
  // Everything on a teammate's line, in arrival order, malformed or not (the behavior's
  // protocol parser makes anything it does not understand UNKNOWN). Lines of robots not in the
  // team are ignored.
  void OnTeammateMessage(std::string_view teammate, const protocol::RobotMessage& message);
  // Cover sightings that arrived on rt/map/cover (already decoded and checked by the wire,
  // nodes/map/cover_wire.hpp). Only teammates' reach the behavior (at the next tick); a
  // sighting from any other robot (itself included) is dropped and counted. Ignored when
  // share_cover is off.
  void OnTeammateCover(std::vector<map::CoverSighting> sightings);
  void OnTeammateLiveliness(std::string_view teammate, int alive_writers) {
    team_.OnLiveliness(teammate, alive_writers);
  }
  // No fresh evidence about the teammate by a ResumeGuard's deadline: treat it as lost.
  void OnTeammatePresumedLost(std::string_view teammate) { team_.OnPresumedLost(teammate); }

  // Call whenever the clock has advanced. After an end, further calls return nothing.
  DriverStep Step(std::int64_t now_ns);

  const behavior::Outputs& last() const { return last_; }
  const TeamMonitor& team() const { return team_; }
  const BehaviorNodeOptions& options() const { return options_; }
  // Cover sightings dropped by OnTeammateCover because their robot is not a teammate.
  std::uint64_t cover_not_teammate() const { return cover_not_teammate_; }

 private:
  std::optional<report::EndReason> EndDue(std::int64_t now_ns);
  void HandLostToBehavior();  // newly lost teammates into the next tick's inputs
  // Every teammate lost and this robot not in END: it ends COMPANION_LOST.
  bool Alone() const { return team_.all_lost() && last_.state != behavior::State::kEnd; }

  BehaviorNodeOptions options_;
  std::unique_ptr<behavior::Controller> controller_;
  util::Periodic tick_;
  behavior::Inputs pending_;
  behavior::Outputs last_;
  TeamMonitor team_;
  std::optional<std::int64_t> done_since_ns_;
  bool ended_ = false;
  std::uint64_t cover_not_teammate_ = 0;
};

// The product's behavior for a robot of calibration `config`, briefed as `overwatch mission`
// briefs it with its default options (name, teammates, the default endpoint radius, the robot
// config). Throws std::invalid_argument for invalid options or config.
std::unique_ptr<behavior::Controller> MakeMissionController(const BehaviorNodeOptions& options,
                                                            const robot::RobotConfig& config);

}  // namespace overwatch::nodes
