#pragma once
// Tunables of the bounding-overwatch behavior. Every default is reasoned from the robot, its
// sensors or the seed (ARL-MR-589), never from a particular arena: see docs/behavior.md.
// The robot's calibration is not a tunable: it comes from its robot config (`robot`).
// Units: metres, seconds, radians.
#include <optional>
#include <string>
#include <vector>

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/core/behavior/messenger.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace overwatch::behavior {

struct BehaviorOptions {
  std::string robot_name;              // this robot, e.g. "r4"
  std::vector<std::string> teammates;  // the other robots of the team: 1 to 4, distinct names
                                       // of [a-z][a-z0-9_]{0,15}, none robot_name

  // Mission: the beacon is a square panel of this side (the mission briefing gives it).
  double beacon_side_m = 0.6;
  double endpoint_radius_m = 1.5;  // END must be within this of the beacon
  double end_range_m = 1.0;        // stop short of the beacon at this range (at most 2/3 of
                                   // endpoint_radius_m is used: see EndRange())
  double end_lateral_m = 0.6;      // final stop this far beside the beacon line, so two fit
  // The direction the beacon panel faces (its outward normal), absolute (compass frame), when
  // the briefing gives it: a team of 3+ anchors its END slots on it (end_slots.hpp). Without
  // it the slots are anchored on the team's side of the beacon (less exact: docs/behavior.md).
  std::optional<double> beacon_facing_rad;
  // With the facing, the free wall either side of the beacon (end_slots.hpp SideRoom: the
  // briefing measures it over EndZoneDepth): it keeps the END slots off a corner. Unlimited
  // when not briefed, and unused without beacon_facing_rad.
  SideRoom beacon_side_room;

  // Driving (seed: NormalForwardSpeed 0.3 m/s; DANGER raises it).
  double normal_speed_mps = 0.3;
  double danger_speed_mps = 0.5;
  double danger_hold_s = 6.0;  // how long one DANGER keeps the speed up
  double max_turn_rate_radps = 0.8;
  double approach_gain_per_s = 0.8;  // speed <= gain * (free distance ahead - stop distance)

  // Distances of the seed (15 in and 30 in) and the cover goal.
  double safe_distance_m = 0.381;  // the seed's SafeDistance (15 in): closest approach ahead
  // MoveToWall stops with the wall this far ahead of the front sonars, "about 15 in". Not the full
  // 0.381: the front sonars sit 0.40 m ahead of the centre, and the centre must end inside the
  // 0.8 m cover radius with room for sonar noise and an oblique approach (docs/behavior.md).
  double wall_stop_m = 0.33;
  double open_clearance_m = 0.762;     // MoveIntoOpen: clearance from every obstacle
  double cover_offset_m = 0.6;         // cover goal: robot centre this far from the wall line
  double cover_inset_m = 0.5;          // cover goal: this far inside the wall's end
  double min_side_clearance_m = 0.30;  // sonar side distance below which driving steers away
  // The safety layer (obstacle_memory.hpp): no motion brings the collision circle closer than
  // this to a remembered echo it is approaching; 0 turns the layer off.
  double safety_margin_m = 0.06;

  // Cover choice.
  double min_progress_m = 1.0;         // a bound must bring the robot this much closer
  double max_bound_m = 6.0;            // longest bound: the watcher still sees the mover (docs)
  double scan_pan_offset_rad = 0.40;   // the two cameras look this far either side of the beacon
  double start_tie_tolerance_m = 0.5;  // START ranges closer than this are a tie (name decides)
  // Share cover sightings with the team and choose cover from the team's (team_cover.hpp).
  // Off by default: measured on trio, lab and corridor it lowers the share of bounds ending in
  // cover (docs/mapping.md "Shared cover"), so it stays an experiment until that is fixed.
  bool share_cover = false;

  // Timing.
  double stopped_hold_s = 0.3;      // measured still this long before WATCHING is sent
  double routine_timeout_s = 60.0;  // any single movement routine gives up after this

  // This robot's calibration (cameras, sonar layout, base, LADAR), from its robot config file;
  // no default (a default-constructed one is invalid).
  robot::RobotConfig robot;
  MessengerOptions messages;

  // Throws std::invalid_argument (util::OptionError for ranges) naming the field and its
  // allowed range; robot as robot::RobotConfig::Validate.
  void Validate() const;
  // The range at which MoveToWaypoint ends: end_range_m, but never beyond two thirds of the
  // endpoint radius (noise in the range estimate must not put the robot outside it).
  double EndRange() const;
};

}  // namespace overwatch::behavior
