#pragma once
// Everything that shapes one `overwatch mission` run besides the arena and the seed.
// Each Validate() throws std::invalid_argument naming the field and its allowed range.
#include <cstdint>
#include <optional>

#include "overwatch/mission/message_channel.hpp"
#include "overwatch/mission/mission_metrics.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/sim_options.hpp"

namespace overwatch::mission {

// How often each part of the loop runs, in Hz of sim time. Rates need not divide each other:
// every activity fires at exact multiples of its own period (see overwatch/util/periodic.hpp).
struct TickRates {
  double physics_hz = 50.0;   // World::Step; [1, 1000]
  double behavior_hz = 20.0;  // Step of every behavior; [1, 1000]
  double sonar_hz = 10.0;     // [0.1, 1000]
  double odometry_hz = 20.0;  // compass and odometry; [0.1, 1000]
  double camera_hz = 10.0;    // frames of the cameras the behavior asked for; [0.1, 1000]
  double ladar_hz = 0.0;      // 0: LADAR not sampled; else [0.1, 1000]
  void Validate() const;
};

struct MissionOptions {
  TickRates rates;
  double max_sim_time_s = 900.0;    // the run fails if not done by then; (0, 86400]
  double endpoint_radius_m = 1.5;   // END must be reached this close to the beacon; (0, 20]
  // 0: as fast as possible; otherwise sim seconds per wall second (1 = --realtime); [0, 1000].
  double realtime_factor = 0.0;
  double progress_every_s = 1.0;    // sim seconds between progress callbacks; (0, 3600]
  bool write_frames = true;         // with an out dir: annotated frames at state changes too
  // Robots share cover sightings (issue 12 §2) on a channel of their own with the options of
  // `channel`; every robot is briefed with it (BehaviorOptions::share_cover). Off by default
  // (see there).
  bool share_cover = false;
  MetricsOptions metrics;
  ChannelOptions channel;           // channel.seed is ignored: see channel_seed
  // Seeds the channel's loss and jitter; empty: derived from the mission seed.
  std::optional<std::uint64_t> channel_seed;
  // Each robot's calibration, which the simulator builds it from and its behavior is briefed
  // with: `overwatch mission --robot-config FILE` for every robot (default: the installed
  // ATRV-Jr). No default here (an empty config is invalid).
  robot::RobotConfigs robots;
  sim::SimOptions sim;  // what is only simulation (noise, dropouts, sub-steps)
  void Validate() const;
};

}  // namespace overwatch::mission
