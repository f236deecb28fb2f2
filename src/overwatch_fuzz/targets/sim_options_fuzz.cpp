// ParseSimOptionsText on any text (sim_options.hpp). The contract: a SimOptionsError whose
// what() is one line "fuzz.yaml: <key>: <problem>", or options that pass Validate() and with
// which the World runs the lab arena (or refuses it with std::invalid_argument, e.g. a robot
// radius the lab's starts have no room for). The World is then driven and sensed briefly; the
// cameras are rendered only up to 640x480 (a 4096x4096 frame per input would make the target
// too slow to explore; the renderer has its own tests at size).
// Structure-aware: linked with the YAML mutator; seeded with the test options files.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "fuzz_check.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/sim_options.hpp"
#include "overwatch/sim/world.hpp"
#include "sim_checks.hpp"

namespace {

using namespace overwatch;

const char* const kSource = "fuzz.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::SimOptions options;
  try {
    options = sim::ParseSimOptionsText(text, kSource);
  } catch (const sim::SimOptionsError& e) {
    fuzz::ExpectKeyedError(e, kSource, "SimOptionsError");
    return 0;
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("ParseSimOptionsText threw ") + typeid(e).name() +
               ", not SimOptionsError: " + e.what());
  }
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    fuzz::Fail(std::string("accepted options fail Validate(): ") + e.what());
  }
  try {
    sim::World world(fuzz::Lab(), options, fuzz::SmallCameraRobot(), 1);
    fuzz::DriveAndSense(world, true);
  } catch (const std::invalid_argument& e) {
    fuzz::ExpectOneLine(e, "World");
  }
  return 0;
}
