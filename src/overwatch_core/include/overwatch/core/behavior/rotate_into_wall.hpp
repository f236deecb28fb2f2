#pragma once
// RotateIntoWall (ARL-MR-589 3.3.2): turn in place until the robot is parallel to the cover wall,
// facing along it toward the wall's end nearer the endpoint, so that the endpoint stays on the
// wall's side (the seed's WayPointSide) and the next bound starts by driving past that end.
// First turns to the wall direction estimated from the cameras, then squares up on the side
// sonars that look at the wall (the seed stops the rotation with CheckSonar).
#include <cstdint>

#include "overwatch/core/behavior/orient_vehicle.hpp"

namespace overwatch::behavior {

class RotateIntoWall {
 public:
  // heading_rad: odometry-frame direction along the wall to face. wall_on_left: which side the
  // wall will be on once facing that way.
  void Start(double heading_rad, bool wall_on_left, std::int64_t now_ns);
  RoutineStep Step(const DriveContext& ctx);

 private:
  enum class Phase : std::uint8_t { kCoarse, kSquareUp, kFinal };
  // Heading correction from two perpendicular side sonars, if both see the wall.
  std::optional<double> SonarCorrection(const WorldModel& world) const;

  Phase phase_ = Phase::kCoarse;
  bool wall_on_left_ = true;
  OrientVehicle turn_;
};

}  // namespace overwatch::behavior
