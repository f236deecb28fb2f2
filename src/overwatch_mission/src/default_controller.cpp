#include <memory>

#include "overwatch/core/behavior/bounding_behavior.hpp"
#include "overwatch/mission/controller.hpp"

namespace overwatch::mission {
namespace {

// The briefing a robot gets: its name, its companion, the endpoint radius and its own
// calibration (its robot config). Nothing else about the arena (the beacon and cover it must
// find itself).
behavior::BehaviorOptions Briefing(const RobotSetup& setup) {
  behavior::BehaviorOptions options;
  options.robot_name = setup.name;
  options.companion_name = setup.companions.empty() ? std::string() : setup.companions.front();
  if (setup.mission) {
    options.endpoint_radius_m = setup.mission->endpoint_radius_m;
    options.robot = setup.mission->robots.For(setup.name);
  }
  return options;
}

class BoundingController : public Controller {
 public:
  explicit BoundingController(const RobotSetup& setup) : behavior_(Briefing(setup)) {}
  behavior::Outputs Step(const behavior::Inputs& inputs) override { return behavior_.Step(inputs); }

 private:
  behavior::BoundingBehavior behavior_;
};

}  // namespace

ControllerFactory DefaultControllerFactory() {
  return [](const RobotSetup& setup) -> std::unique_ptr<Controller> {
    return std::make_unique<BoundingController>(setup);
  };
}

}  // namespace overwatch::mission
