#pragma once
// How the mission runner gets the per-robot behavior it ticks: a factory of behavior::Controller
// (overwatch/core/behavior/controller.hpp, the seam the deployment's behavior node uses too).
// The runner owns one Controller per robot. The default factory builds the bounding-overwatch
// behavior; tests and experiments may pass their own (a scripted robot, a fault injector).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/core/behavior/controller.hpp"
#include "overwatch/mission/mission_options.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::mission {

using Controller = behavior::Controller;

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
