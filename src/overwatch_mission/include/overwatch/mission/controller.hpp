#pragma once
// The seam between the mission runner and the per-robot behavior it ticks. The runner owns one
// Controller per robot and calls Step at the behavior rate with everything new since the last
// call (behavior_io.hpp). The default factory builds the bounding-overwatch behavior; tests and
// experiments may pass their own (a scripted robot, a fault injector).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/mission/mission_options.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::mission {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual behavior::Outputs Step(const behavior::Inputs& inputs) = 0;
};

// What a factory is told about the robot it builds a controller for. The arena is the runner's
// and outlives the controller; a real behavior must not read the arena's ground truth (beacon,
// cover), it has only its sensors; it may use its own start pose and companions' names.
// mission gives what the robot is briefed with (endpoint radius) and knows of itself (its
// robot config in mission->robots).
struct RobotSetup {
  std::string name;
  std::vector<std::string> companions;  // every other robot, arena order
  const sim::Arena* arena = nullptr;
  const MissionOptions* mission = nullptr;
};

using ControllerFactory = std::function<std::unique_ptr<Controller>(const RobotSetup&)>;

// The product's behavior (BoundingBehavior with default options).
ControllerFactory DefaultControllerFactory();

}  // namespace overwatch::mission
