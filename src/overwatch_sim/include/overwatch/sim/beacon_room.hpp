#pragma once
// The free wall either side of the beacon: what the mission briefing tells the robots so that a
// team's END slots keep off a corner (the behavior's end_slots.hpp, SideRoom; docs/behavior.md,
// "END slots"). Measured on the arena's geometry, the way a mission planner reads a floor plan.
#include "overwatch/sim/arena.hpp"

namespace overwatch::sim {

// Lengths along the beacon's wall from the panel centre; ccw: toward the facing direction
// turned +90 degrees, cw: the other way.
struct BeaconSideRoom {
  double ccw_m = 0;
  double cw_m = 0;
};

// Rays along the beacon's wall, each side, from points kStepM to depth_m in front of it every
// kStepM, against the border walls, cover and obstacles (not intruders: they move); each side's
// room is the nearest hit. Always finite: the room is closed. Precondition: depth_m > 0.
inline constexpr double kBeaconRoomStepM = 0.1;
BeaconSideRoom MeasureBeaconSideRoom(const Arena& arena, double depth_m);

}  // namespace overwatch::sim
