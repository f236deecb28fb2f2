// Sonar, compass, odometry and LADAR against known geometry.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "overwatch/sim/world.hpp"
#include "sim_test_util.hpp"

namespace overwatch::sim {
namespace {

using test::AtrvJr;

using test::Ideal;
using test::Room;
constexpr double kPi = 3.14159265358979323846;

// Robot at (2, 2) facing east in the 6 x 4 room: the walls are 4 m ahead, 2 m left, right and
// behind the centre; each reading is that minus the mount's offset along the beam.
TEST(WorldSonar, ReadsTheDistanceToTheWallOnEachSide) {
  World world(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  const robot::SonarRing ring = world.Sonar("r4");
  EXPECT_NEAR(ring[8], 4.0 - 0.40, 1e-9);    // front, on the axis
  EXPECT_NEAR(ring[3], 2.0 - 0.275, 1e-9);   // left, beam at +90 deg
  EXPECT_NEAR(ring[13], 2.0 - 0.275, 1e-9);  // right
  // Rear: beams at +-170 deg, cones 25 deg wide: each cone holds the wall's normal (180 deg), so
  // the nearest point in it is the foot of the perpendicular.
  EXPECT_NEAR(ring[0], 2.0 - 0.40, 1e-9);
  EXPECT_NEAR(ring[16], 2.0 - 0.40, 1e-9);
  // The fan of 5 rays has no ray on the normal: its edge ray (2.5 deg past it) is its nearest.
  SimOptions rays = Ideal();
  rays.sonar.exact_cone = false;
  World fan(Room("  r4: [2.0, 2.0, 0]\n"), rays, AtrvJr(), 1);
  const double edge_off_normal = AtrvJr().sonar.beam_width_rad / 2 - 10 * kPi / 180;
  EXPECT_NEAR(fan.Sonar("r4")[0], (2.0 - 0.40) / std::cos(edge_off_normal), 1e-9);
  for (double r : ring) EXPECT_TRUE(std::isfinite(r));
}

TEST(WorldSonar, FollowsTheRobotsHeading) {
  World world(Room("  r4: [2.0, 2.0, 90]\n"), Ideal(), AtrvJr(), 1);  // facing north
  const robot::SonarRing ring = world.Sonar("r4");
  EXPECT_NEAR(ring[8], 2.0 - 0.40, 1e-9);   // north wall
  EXPECT_NEAR(ring[3], 2.0 - 0.275, 1e-9);  // left = west wall
  EXPECT_NEAR(ring[13], 4.0 - 0.275, 1e-9); // right = east wall
}

TEST(WorldSonar, NoiseDropoutsAndRangeLimits) {
  SimOptions options = Ideal();
  options.sonar.noise_sigma_m = 0.02;
  options.sonar.dropout_probability = 0.2;
  World world(Room("  r4: [2.0, 2.0, 0]\n"), options, AtrvJr(), 7);
  int dropouts = 0;
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 500; ++k) {
    const double r = world.Sonar("r4")[3];
    if (!std::isfinite(r)) {
      ++dropouts;
      continue;
    }
    sum += r;
    ++n;
  }
  EXPECT_NEAR(dropouts / 500.0, 0.2, 0.06);
  EXPECT_NEAR(sum / n, 1.725, 0.01);
  World far(ParseArenaText("name: big\nsize: [20, 20]\nendpoint: {at: [19.95, 10], facing_deg: "
                           "180, width: 0.6, squares: 4}\ncover: []\nrobots:\n  r4: [10, 10, 0]\n",
                           "big"),
            Ideal(), AtrvJr(), 1);
  EXPECT_TRUE(std::isinf(far.Sonar("r4")[8]));  // 9.6 m > the ring's max range
}

TEST(WorldSonar, NearFieldSaturatesAtMinimumRange) {
  World world(Room("  r4: [0.45, 2.0, 180]\n"), Ideal(), AtrvJr(), 1);  // front face 0.05 m from the wall
  EXPECT_DOUBLE_EQ(world.Sonar("r4")[8], AtrvJr().sonar.min_range_m);
}

TEST(WorldSonar, SeesTheOtherRobotAndIntruders) {
  World world(Room("  r4: [1.0, 2.0, 0]\n  r5: [3.0, 2.0, 0]\n",
                   "cover: []\nintruders:\n  - {path: [[1.0, 0.8], [1.1, 0.8]], speed: 0}\n"),
              Ideal(), AtrvJr(), 1);
  EXPECT_NEAR(world.Sonar("r4")[8], 3.0 - 0.4 - 1.4, 1e-9);      // r5's near surface
  EXPECT_NEAR(world.Sonar("r5")[0], 3.0 - 0.4 - 1.4, 0.02);      // r4, seen from behind
  EXPECT_NEAR(world.Sonar("r4")[13], 2.0 - 0.275 - 0.8 - 0.2, 1e-9);  // the intruder
}

TEST(WorldLadar, RangesToWallsFollowLaserScanSemantics) {
  World world(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  const robot::LadarScan scan = world.Ladar("r4");
  ASSERT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_NEAR(scan.angle_min_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(scan.angle_increment_rad, kPi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(scan.range_max_m, 8.0);
  EXPECT_NEAR(scan.ranges_m[90], 4.0 - 0.2, 1e-5);  // ahead, from the mount at x = 0.2
  EXPECT_NEAR(scan.ranges_m[180], 2.0, 1e-5);       // +90 deg: north wall
  EXPECT_NEAR(scan.ranges_m[0], 2.0, 1e-5);         // -90 deg: south wall
  EXPECT_NEAR(scan.ranges_m[135], 2.0 / std::sin(kPi / 4), 1e-5);  // +45 deg
  robot::RobotConfig without = AtrvJr();
  without.ladar.fitted = false;
  EXPECT_TRUE(
      World(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), without, 1).Ladar("r4").ranges_m.empty());
}

// Drive a long arc: the odometry's wheel scale errors make its pose wander away from the truth
// and the error grows; the compass stays within its white noise of the true heading.
TEST(WorldOdometry, OdometryDriftsButTheCompassDoesNot) {
  const Arena big = ParseArenaText(
      "name: big\nsize: [20, 20]\nendpoint: {at: [19.95, 10], facing_deg: 180, width: 0.6, "
      "squares: 4}\ncover: []\nrobots:\n  r4: [10, 6, 0]\n",
      "big");
  World world(big, SimOptions{}, AtrvJr(), 3);
  world.SetCommand("r4", {0.4, 0.1});  // a 4 m radius circle
  auto position_error = [&] {
    return (world.Odometry("r4").pose.position() - world.Truth("r4").pose.position()).norm();
  };
  world.Step(10.0);
  const double early = position_error();
  double compass_sum = 0;
  double compass_max = 0;
  for (int k = 0; k < 100; ++k) {
    world.Step(0.5);
    const double e = std::remainder(world.Compass("r4") - world.Truth("r4").pose.yaw_rad, 2 * kPi);
    compass_sum += e;
    compass_max = std::max(compass_max, std::abs(e));
  }
  EXPECT_EQ(world.Truth("r4").collisions, 0);
  EXPECT_GT(position_error(), 0.05);
  EXPECT_GT(position_error(), 2 * early);
  EXPECT_LT(compass_max, 5 * SimOptions{}.compass.noise_sigma_rad);
  EXPECT_LT(std::abs(compass_sum / 100), 0.01);
  EXPECT_GT(compass_max, 0.0);  // it is noisy
}

// A cover wall whose end points at the robot: 0.6 m ahead of the front sonar, 0.05 m off its
// axis, running away at 3 degrees. The cone reads the end; the old fan of 5 rays stepped over it
// and read the far wall (the blind spot behind the collisions of issue 11's benchmark).
TEST(WorldSonar, TheFrontConeSeesAWallEndPointingAtIt) {
  const Arena arena = Room("  r4: [2.0, 2.0, 0]\n", "cover:\n  - [[3.0, 2.05], [4.5, 2.13]]\n");
  World exact(arena, Ideal(), AtrvJr(), 1);
  EXPECT_NEAR(exact.Sonar("r4")[8], std::hypot(0.6, 0.05), 1e-9);
  SimOptions rays = Ideal();
  rays.sonar.exact_cone = false;
  World fan(arena, rays, AtrvJr(), 1);
  EXPECT_NEAR(fan.Sonar("r4")[8], 6.0 - 2.4, 1e-9);
}

TEST(WorldOdometry, IdealOdometryMatchesTruthAndStandingStillDoesNotDrift) {
  World ideal(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  ideal.SetCommand("r4", {0.3, 0.2});
  ideal.Step(5.0);
  EXPECT_NEAR(ideal.Odometry("r4").pose.x_m, ideal.Truth("r4").pose.x_m, 1e-9);
  EXPECT_NEAR(ideal.Odometry("r4").pose.yaw_rad, ideal.Truth("r4").pose.yaw_rad, 1e-9);
  World still(Room("  r4: [2.0, 2.0, 0]\n"), SimOptions{}, AtrvJr(), 1);
  still.Step(30.0);
  EXPECT_DOUBLE_EQ(still.Odometry("r4").pose.x_m, 2.0);
  EXPECT_DOUBLE_EQ(still.Odometry("r4").velocity.linear_mps, 0.0);
}

}  // namespace
}  // namespace overwatch::sim
