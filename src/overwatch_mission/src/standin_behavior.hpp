#pragma once
// STAND-IN, to be deleted when overwatch_core's BoundingBehavior lands: a crude leapfrogging
// pair so that `overwatch mission`, its report and pictures can be exercised end to end. It
// CHEATS (it reads the beacon position from the arena) and has no vision and no obstacle
// avoidance beyond stopping at a close front echo. Not the product behavior.
#include <cstdint>
#include <optional>
#include <string>

#include "overwatch/mission/controller.hpp"

namespace overwatch::mission::standin {

class LeapfrogBehavior : public Controller {
 public:
  explicit LeapfrogBehavior(const RobotSetup& setup);
  behavior::Outputs Step(const behavior::Inputs& inputs) override;

 private:
  void Estimate(const behavior::Inputs& inputs);
  void Handle(const behavior::Inputs& inputs);
  void StartBound(int turn);
  Twist2D Drive(const behavior::Inputs& inputs);
  void Announce(std::int64_t now_ns, behavior::Outputs& out);
  std::string StandingText() const;

  std::string name_;
  std::string companion_;
  Eigen::Vector2d beacon_;       // CHEAT: ground truth
  Eigen::Vector2d final_stop_;   // where this robot ends, in front of the beacon
  bool first_ = false;           // bounds first
  Pose2D pose_;                  // dead reckoning: compass heading + odometry speed
  std::optional<std::int64_t> last_ns_;
  behavior::State state_ = behavior::State::kStart;
  Eigen::Vector2d bound_start_;
  bool arrived_ = false;
  bool solo_ = false;
  int turn_ = 0;
  int handled_ = -1;
  std::uint32_t number_ = 0;
  std::optional<std::int64_t> announced_ns_;
  std::string announced_text_;
  double speed_mps_ = 0;
};

}  // namespace overwatch::mission::standin
