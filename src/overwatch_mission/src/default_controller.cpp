#include <memory>

#include "overwatch/mission/controller.hpp"

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/sim/beacon_room.hpp"

namespace overwatch::mission {
namespace {

// The briefing a robot gets: its name, its teammates, the endpoint radius, the direction the
// beacon faces (which wall it hangs on: a team's END slots are anchored on it) and how much
// free wall there is either side of it (they keep off a corner), and its own calibration (its
// robot config). Nothing else about the arena (the beacon and cover it must find itself).
behavior::BehaviorOptions Briefing(const RobotSetup& setup) {
  behavior::BehaviorOptions options;
  options.robot_name = setup.name;
  options.teammates = setup.companions;
  if (setup.mission) {
    options.endpoint_radius_m =
        behavior::TeamEndpointRadius(setup.mission->endpoint_radius_m, setup.companions.size() + 1);
    options.robot = setup.mission->robots.For(setup.name);
    options.share_cover = setup.mission->share_cover;
  }
  if (setup.arena) {
    options.beacon_facing_rad = setup.arena->endpoint.facing_rad;
    const sim::BeaconSideRoom room = sim::MeasureBeaconSideRoom(
        *setup.arena, behavior::EndZoneDepth(options.endpoint_radius_m, options.robot.base.radius_m));
    options.beacon_side_room = {room.ccw_m, room.cw_m};
  }
  return options;
}

}  // namespace

ControllerFactory DefaultControllerFactory() {
  return [](const RobotSetup& setup) { return behavior::MakeBoundingController(Briefing(setup)); };
}

}  // namespace overwatch::mission
