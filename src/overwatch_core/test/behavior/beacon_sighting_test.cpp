#include "overwatch/core/behavior/beacon_sighting.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.hpp"
#include "robot_fixture.hpp"

namespace overwatch::behavior {
namespace {

using testing::RenderScene;
using testing::TestBeacon;
using testing::TestScene;

cv::Mat View(const Eigen::Vector2d& beacon_at, double facing_rad, double camera_yaw = 0) {
  TestScene scene;
  scene.beacon = TestBeacon{beacon_at, facing_rad, 0.6, 0.5};
  CameraPose pose;
  pose.yaw_rad = camera_yaw;
  return RenderScene(scene, pose, AtrvJrConfig().camera);
}

TEST(BeaconSighting, RangeFromApparentHeightHeadOn) {
  for (double range : {2.0, 4.0, 7.0, 11.0}) {
    const auto s = SightBeacon(View({range, 0.0}, M_PI), 1.0472, 0.6);
    ASSERT_TRUE(s) << range;
    EXPECT_NEAR(s->range_m, range, 0.08 * range) << range;
    EXPECT_NEAR(s->angle_rad, 0.0, 0.01);
    EXPECT_FALSE(s->size_clipped);
  }
}

TEST(BeaconSighting, ObliqueViewKeepsTheRangeAndGivesTheBearing) {
  // 50 degrees off the panel's normal and 15 degrees left of the optical axis.
  const double bearing = 15.0 * M_PI / 180.0;
  const Eigen::Vector2d at(5.0 * std::cos(bearing), 5.0 * std::sin(bearing));
  const auto s = SightBeacon(View(at, M_PI + bearing + 50.0 * M_PI / 180.0), 1.0472, 0.6);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->range_m, 5.0, 0.4);
  EXPECT_NEAR(s->angle_rad, bearing, 0.02);
}

TEST(BeaconSighting, CloseUpIsClipped) {
  const auto s = SightBeacon(View({0.5, 0.0}, M_PI), 1.0472, 0.6);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->size_clipped);
}

TEST(BeaconSighting, NothingWithoutTheBeacon) {
  TestScene scene;
  scene.walls.push_back({{3.0, -2.0}, {3.0, 2.0}, true});
  EXPECT_FALSE(
      SightBeacon(RenderScene(scene, CameraPose{}, AtrvJrConfig().camera), 1.0472, 0.6));
  EXPECT_FALSE(SightBeacon(View({5.0, 0.0}, M_PI, M_PI), 1.0472, 0.6));  // behind the camera
}

}  // namespace
}  // namespace overwatch::behavior
