#include "overwatch/mission/controller.hpp"

#include "standin_behavior.hpp"

namespace overwatch::mission {

// STAND-IN until overwatch_core's BoundingBehavior lands; then this builds that instead.
ControllerFactory DefaultControllerFactory() {
  return [](const RobotSetup& setup) -> std::unique_ptr<Controller> {
    return std::make_unique<standin::LeapfrogBehavior>(setup);
  };
}

}  // namespace overwatch::mission
