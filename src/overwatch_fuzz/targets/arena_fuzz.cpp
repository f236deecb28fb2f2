// ParseArenaText on any text (arena.hpp, docs/arenas.md). The contract: an ArenaError whose
// what() is one line "fuzz.yaml: <key>: <problem>", or an arena that passes ValidateArena again
// and that the World accepts with the default options (their robot radius is below the
// default robot_clearance_m) unless the camera sits at or above the walls, which the World
// refuses with std::invalid_argument (sim_options.hpp: mount height "checked by World"). The
// accepted arena is then driven and sensed briefly (sim_checks.hpp).
// Structure-aware: linked with the YAML mutator; seeded with the shipped and test arenas.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "fuzz_check.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/world.hpp"
#include "sim_checks.hpp"

namespace {

using namespace overwatch;

const char* const kSource = "fuzz.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::Arena arena;
  try {
    arena = sim::ParseArenaText(text, kSource);
  } catch (const sim::ArenaError& e) {
    fuzz::ExpectKeyedError(e, kSource, "ArenaError");
    return 0;
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("ParseArenaText threw ") + typeid(e).name() + ", not ArenaError: " +
               e.what());
  }
  try {
    sim::ValidateArena(arena);
  } catch (const sim::ArenaError& e) {
    fuzz::Fail(std::string("an accepted arena fails ValidateArena: ") + e.what());
  }

  const robot::RobotConfig& robot = fuzz::SmallCameraRobot();
  const bool camera_above_walls = robot.camera.mount_height_m >= arena.wall_height_m;
  try {
    sim::World world(arena, sim::SimOptions{}, robot, 1);
    OW_FUZZ_CHECK(!camera_above_walls, "the World accepts wall_height " +
                                           std::to_string(arena.wall_height_m) +
                                           " at or below the camera");
    fuzz::DriveAndSense(world, true);
  } catch (const std::invalid_argument& e) {
    fuzz::ExpectOneLine(e, "World");
    OW_FUZZ_CHECK(camera_above_walls, std::string("the World refuses an accepted arena: ") + e.what());
  }
  return 0;
}
