#pragma once
// Shared by the arena and options targets: drive a World briefly and check what its sensors
// promise (world.hpp, range_sensors.hpp, camera_renderer.hpp).
#include <string>

#include "fuzz_check.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/world.hpp"

namespace overwatch::fuzz {

// config/arenas/lab.yaml, loaded once.
const sim::Arena& Lab();

// config/robots/atrv_jr.yaml, loaded once, with 64x48 cameras: the frame's size does not change
// the geometry, and speed does matter.
const robot::RobotConfig& SmallCameraRobot();

// A loader's keyed error (sim::ArenaError, sim::SimOptionsError): one line
// "<source>: <key>: <problem>", with the file, key and problem it names not empty.
template <class KeyedError>
void ExpectKeyedError(const KeyedError& e, const std::string& source, const char* kind) {
  ExpectOneLine(e, kind);
  OW_FUZZ_CHECK(e.file() == source && !e.key().empty() && !e.problem().empty(), e.what());
  OW_FUZZ_CHECK(std::string(e.what()).rfind(source + ": " + e.key() + ": ", 0) == 0, e.what());
}

// Every robot drives forward and turns for 0.3 s with both cameras panned; then sonar, LADAR,
// compass, odometry, ground truth and (when render is true) both cameras are read and checked:
// sonar in the robot config's [min_range_m, max_range_m] or +inf; LADAR beams as configured
// (none when not fitted),
// never NaN; frames of the configured size, CV_8UC3; poses finite.
void DriveAndSense(sim::World& world, bool render);

}  // namespace overwatch::fuzz
