#include <memory>

#include "overwatch/core/behavior/bounding_behavior.hpp"
#include "overwatch/mission/controller.hpp"

namespace overwatch::mission {
namespace {

// The briefing a robot gets: its name, its companion, the endpoint radius and its own camera
// calibration. Nothing else about the arena (the beacon and cover it must find itself).
behavior::BehaviorOptions Briefing(const RobotSetup& setup) {
  behavior::BehaviorOptions options;
  options.robot_name = setup.name;
  options.companion_name = setup.companions.empty() ? std::string() : setup.companions.front();
  if (setup.mission) {
    const sim::CameraOptions& camera = setup.mission->sim.camera;
    options.endpoint_radius_m = setup.mission->endpoint_radius_m;
    options.camera.hfov_rad = camera.hfov_rad;
    options.camera.height_m = camera.mount_height_m;
    options.camera.mount_forward_m = camera.mount_forward_m;
    options.camera.lateral_offset_m = camera.lateral_offset_m;
    options.camera.pan_min_rad = camera.pan_min_rad;
    options.camera.pan_max_rad = camera.pan_max_rad;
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
