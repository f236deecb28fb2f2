#pragma once
// Shared by the arena and options targets: drive a World briefly and check what its sensors
// promise (world.hpp, range_sensors.hpp, camera_renderer.hpp).
#include "overwatch/sim/world.hpp"

namespace overwatch::fuzz {

// Every robot drives forward and turns for 0.3 s with both cameras panned; then sonar, LADAR,
// compass, odometry, ground truth and (when render is true) both cameras are read and checked:
// sonar in [kMinRangeM, kMaxRangeM] or +inf; LADAR beams as configured (none when disabled),
// never NaN; frames of the configured size, CV_8UC3; poses finite.
void DriveAndSense(sim::World& world, bool render);

}  // namespace overwatch::fuzz
