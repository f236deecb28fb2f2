#include "geometry2d.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace overwatch::sim::geo {
namespace {

TEST(Geometry2d, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5 - 4 * kPi), 0.5, 1e-12);
}

TEST(Geometry2d, RaySegmentHitsAtDistanceAndReportsWhereAlong) {
  double u = -1;
  const auto t = RaySegment({0, 0}, {1, 0}, {2, -1}, {2, 3}, &u);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 2.0, 1e-12);
  EXPECT_NEAR(u, 0.25, 1e-12);
  EXPECT_FALSE(RaySegment({0, 0}, {-1, 0}, {2, -1}, {2, 3}).has_value());  // behind
  EXPECT_FALSE(RaySegment({0, 0}, {1, 0}, {2, 1}, {2, 3}).has_value());    // beside
}

TEST(Geometry2d, RayCircleEntersAtNearSurface) {
  const auto t = RayCircle({0, 0}, {0, 1}, {0, 5}, 1.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 4.0, 1e-12);
  EXPECT_FALSE(RayCircle({0, 0}, {0, -1}, {0, 5}, 1.0).has_value());
  EXPECT_FALSE(RayCircle({0, 5}, {0, 1}, {0, 5}, 1.0).has_value());  // inside
}

TEST(Geometry2d, PointSegmentDistanceClampsToEnds) {
  EXPECT_NEAR(PointSegmentDistance({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(PointSegmentDistance({4, 4}, {0, 0}, {1, 0}), 5.0, 1e-12);
}

}  // namespace
}  // namespace overwatch::sim::geo
