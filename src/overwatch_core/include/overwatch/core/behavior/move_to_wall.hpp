#pragma once
// MoveToWall (ARL-MR-589 3.3.4): drive to the cover goal behind the chosen wall, steering on the
// goal (refined by later sightings through UpdateGoal) and slowing on the sonar, and stop when
// the sonar shows the wall wall_stop_m (15 in) ahead, the goal is reached, or within kPassedM of
// it the robot can drive no closer (GuardPath or the safety layer hold it: the wall is nearer
// than its estimate). An obstacle that is
// not the wall stopping the robot short is a problem (kFailed): the bound ends where it is.
// RotateIntoWall is chained by BoundForward.
#include <cstdint>

#include "overwatch/core/behavior/cover_choice.hpp"
#include "overwatch/core/behavior/motion.hpp"

namespace overwatch::behavior {

class MoveToWall {
 public:
  static constexpr double kArrivedM = 0.12;
  static constexpr double kPassedM = 0.4;  // within this, a goal behind or out of reach is done

  void Start(const CoverGoal& goal, const WorldModel& world);
  void UpdateGoal(const CoverGoal& goal) { goal_ = goal; }
  const CoverGoal& goal() const { return goal_; }
  RoutineStep Step(const DriveContext& ctx);

 private:
  // The sonar echo ahead is (about) the target wall rather than something in front of it.
  bool EchoIsWall(const WorldModel& world, double ahead_m) const;

  CoverGoal goal_;
  std::int64_t start_ns_ = 0;
  double timeout_s_ = 0;
};

}  // namespace overwatch::behavior
