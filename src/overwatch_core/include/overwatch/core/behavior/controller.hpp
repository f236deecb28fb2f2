#pragma once
// The seam between whatever ticks a robot's behavior (the in-process mission runner, the
// deployment's behavior node) and the behavior itself. The owner calls Step at the behavior
// rate with everything new since the last call (behavior_io.hpp). MakeBoundingController builds
// the product's behavior; tests and experiments may implement their own (a scripted robot, a
// fault injector).
#include <memory>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/behavior/behavior_options.hpp"

namespace overwatch::behavior {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual Outputs Step(const Inputs& inputs) = 0;
};

// The product's behavior (BoundingBehavior) with these options. Throws std::invalid_argument
// (naming the field) when they are invalid.
std::unique_ptr<Controller> MakeBoundingController(const BehaviorOptions& options);

}  // namespace overwatch::behavior
