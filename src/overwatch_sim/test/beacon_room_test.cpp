#include "overwatch/sim/beacon_room.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace overwatch::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Arena Room() {
  Arena a;
  a.size = {16, 12};
  a.endpoint.at = {15.95, 2.0};  // on the east wall, 2 m from the south-east corner
  a.endpoint.facing_rad = kPi;
  return a;
}

TEST(BeaconSideRoom, CornersOfTheRoom) {
  const BeaconSideRoom r = MeasureBeaconSideRoom(Room(), 3.0);
  // Facing west, ccw along the wall is south: 2 m to the corner; cw north: 10 m.
  EXPECT_NEAR(r.ccw_m, 2.0, 1e-9);
  EXPECT_NEAR(r.cw_m, 10.0, 1e-9);
}

TEST(BeaconSideRoom, AnObstacleInFrontOfTheWallWithinTheDepthOnly) {
  Arena a = Room();
  a.obstacles.push_back({{13.5, 4.5}, {14.5, 4.5}});  // 1.45-2.45 m out, 2.5 m north
  EXPECT_NEAR(MeasureBeaconSideRoom(a, 3.0).cw_m, 2.5, 1e-9);
  EXPECT_NEAR(MeasureBeaconSideRoom(a, 1.4).cw_m, 10.0, 1e-9);  // too far out to matter
}

TEST(BeaconSideRoom, EveryShippedFacingGivesFiniteRoom) {
  for (const double facing : {0.0, kPi / 2, kPi, -kPi / 2}) {
    Arena a;
    a.size = {10, 10};
    a.endpoint.facing_rad = facing;
    a.endpoint.at = Eigen::Vector2d(5, 5) - 4.95 * Eigen::Vector2d(std::cos(facing), std::sin(facing));
    const BeaconSideRoom r = MeasureBeaconSideRoom(a, 2.0);
    EXPECT_NEAR(r.ccw_m, 5.0, 1e-9) << facing;
    EXPECT_NEAR(r.cw_m, 5.0, 1e-9) << facing;
  }
}

}  // namespace
}  // namespace overwatch::sim
