#include "overwatch/core/behavior/controller.hpp"

#include "overwatch/core/behavior/bounding_behavior.hpp"

namespace overwatch::behavior {
namespace {

class BoundingController final : public Controller {
 public:
  explicit BoundingController(const BehaviorOptions& options) : behavior_(options) {}
  Outputs Step(const Inputs& inputs) override { return behavior_.Step(inputs); }

 private:
  BoundingBehavior behavior_;
};

}  // namespace

std::unique_ptr<Controller> MakeBoundingController(const BehaviorOptions& options) {
  return std::make_unique<BoundingController>(options);
}

}  // namespace overwatch::behavior
