#pragma once
// Where a robot of a team of 3 to 5 parks at END, so that every robot fits within the endpoint
// radius without blocking the others (a pair keeps MoveToWaypoint's side-by-side stop, see
// ApproachSide). docs/behavior.md, "END slots".
//
// The slots are a fixed set, one per robot, that every robot computes identically from facts it
// shares with its team: the team size, the team's endpoint radius, the robots' body radius and
// the direction the beacon faces (the mission briefing's, absolute: the compass frame), never
// from where teammates happened to stop. They lie on an arc of radius (team radius -
// kArcMarginM) around the beacon, evenly spread over the widest fan either side of the facing
// direction whose slots stay kWallGapM clear of the beacon's wall (and within kMaxFanRad) and,
// when the briefing gives the free wall either side of the beacon (SideRoom), kWallGapM clear of
// what ends it (a corner, or an obstacle in front of the wall); a slot near that end gets a
// shorter approach, so that its staging point keeps the same gap. Near a corner the fan is
// narrower, and the slots closer together: a team of 5 with the beacon under about 2 m from a
// corner has less than kBodyGapM between neighbours (docs/behavior.md, "END slots").
// Each is reached radially: first its staging point, kApproachM (or less, above) further out on
// the same ray, then straight in, so that the last leg never crosses a neighbouring slot.
//
// Which slot a robot takes: only one robot moves at a time, so the teammates' reported positions
// near the beacon are where they stay while this one parks, and the others are still coming. Of
// the slots no parked teammate occupies (none within a body clearance), of those whose approach
// (self -> staging -> slot) keeps a body clearance from every parked teammate:
//  1. the one that hides the beacon from the fewest robots still coming (a parked body within a
//     body and 0.3 m of a teammate's line of sight to it: squad seeds 2 and 6, where the first
//     to arrive parked in the middle and the last never found the endpoint again);
//  2. then the shortest total approach for the team: this robot's, plus the least sum with which
//     the robots still coming each take one of the slots left (squad seeds 3 and 4, where the
//     last robot, behind a cover wall beside the end zone, was left the slot on the far side of
//     it).
// Failing a clear approach, the free slot whose approach is roomiest; failing that, the slot
// farthest from every parked teammate.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace overwatch::behavior {

inline constexpr double kRadiusPerRobotM = 0.3;
inline constexpr double kArcMarginM = 0.6;     // slot arc inside the radius: reach + range error
inline constexpr double kWallGapM = 0.2;       // slot body to the beacon's wall plane
inline constexpr double kBodyGapM = 0.2;       // between two parked bodies
inline constexpr double kApproachM = 1.0;      // staging point beyond the slot, on its ray
inline constexpr double kMaxFanRad = 1.4;      // 80 degrees either side of the facing direction
inline constexpr double kParkedMarginM = 0.6;  // teammates this far beyond the radius: parked

// The success radius of a team: base_m for 2 robots (the seed's), plus kRadiusPerRobotM for each
// robot beyond two. Precondition: team_size >= 2.
double TeamEndpointRadius(double base_m, std::size_t team_size);

// A spot relative to the beacon, so that it follows the endpoint estimate as it improves on
// the way in: arc_m from it in direction angle_rad (the frame of the positions it was chosen in),
// reached from approach_m further out on the same ray.
struct EndSpot {
  double angle_rad = 0;
  double arc_m = 0;
  double approach_m = 0;
  Eigen::Vector2d At(const Eigen::Vector2d& endpoint) const;
  Eigen::Vector2d StagingAt(const Eigen::Vector2d& endpoint) const;
};

// How far the end zone may spread sideways: the free length from the beacon along its wall to
// the first thing in the way within EndZoneDepth of the wall, each side. ccw: toward the facing
// direction turned +90 degrees; cw: the other way. +inf: not briefed (no limit).
struct SideRoom {
  double ccw_m = std::numeric_limits<double>::infinity();
  double cw_m = std::numeric_limits<double>::infinity();
  // Each side +inf (not briefed) or in [0, 1000] m; else throws util::OptionError
  // "<owner>.ccw_m = <value>: must be in [0, 1000]" (or .cw_m).
  void Validate(std::string_view owner) const;
};

// The band in front of the beacon's wall where what ends the wall sideways matters to a team
// with this radius: out to the outermost slots' staging points (at the edges of the unlimited
// fan), plus a body. The briefing's SideRoom is measured over it; farther out, walls and
// obstacles are for the approach to avoid, not a limit of the fan.
double EndZoneDepth(double radius_m, double body_radius_m);

// What every robot of the team shares about the end: all of it equal on every robot.
struct EndGeometry {
  std::size_t team_size = 3;
  double radius_m = 0;       // the team's endpoint radius (TeamEndpointRadius)
  double body_radius_m = 0;  // the robots' collision circle
  double facing_rad = 0;     // the beacon panel's outward normal, in the frame of the positions
  SideRoom side_room;        // the briefing's (frame-free: lengths along the wall)
};

// The team's slots, in order across the fan (team_size of them).
std::vector<EndSpot> EndSlots(const EndGeometry& geometry);

// The slot a robot at `self` takes at `endpoint` with teammates at `teammates` (all in one frame).
EndSpot ChooseEndSpot(const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                      const std::vector<Eigen::Vector2d>& teammates, const EndGeometry& geometry);

// Without a briefed facing: the direction from the endpoint toward the team's centroid (its open
// side, as all of it came from there). Not shared exactly: each robot's estimates differ.
double FacingFromTeam(const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                      const std::vector<Eigen::Vector2d>& teammates);

}  // namespace overwatch::behavior
