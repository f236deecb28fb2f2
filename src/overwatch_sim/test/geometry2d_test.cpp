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

TEST(Geometry2d, SegmentInSectorIsTheNearestPointInsideTheCone) {
  const double half = 0.2;  // tan(0.2) = 0.2027: at x = 2 the cone spans y in +-0.405
  // Face on: the foot of the perpendicular.
  EXPECT_NEAR(*SegmentInSector({0, 0}, 0, half, {2, -1}, {2, 3}), 2.0, 1e-12);
  // Only one end inside: that end.
  EXPECT_NEAR(*SegmentInSector({0, 0}, 0, half, {2, 0.3}, {2, 3}), std::hypot(2.0, 0.3), 1e-12);
  // Both ends outside, crossing the boundary ray: where it enters the cone.
  EXPECT_NEAR(*SegmentInSector({0, 0}, 0, half, {1, 0.5}, {3, 0.5}), 0.5 / std::sin(half), 1e-9);
  EXPECT_FALSE(SegmentInSector({0, 0}, 0, half, {2, 0.5}, {2, 3}).has_value());   // beside
  EXPECT_FALSE(SegmentInSector({0, 0}, 0, half, {-2, -1}, {-2, 1}).has_value());  // behind
  // The axis turns the cone.
  EXPECT_NEAR(*SegmentInSector({1, 1}, kPi / 2, half, {0, 3}, {2, 3}), 2.0, 1e-12);
}

// A wall end pointing at the sensor is a sliver a fan of rays steps over; the cone finds it.
TEST(Geometry2d, SegmentInSectorFindsAWallEndSeenEdgeOn) {
  const Eigen::Vector2d a(0.6, 0.05);
  const Eigen::Vector2d b(2.1, 0.13);
  for (double offset : {-0.2, -0.1, 0.0, 0.1, 0.2}) {
    EXPECT_FALSE(RaySegment({0, 0}, Direction(offset), a, b).has_value()) << offset;
  }
  EXPECT_NEAR(*SegmentInSector({0, 0}, 0, 0.2, a, b), a.norm(), 1e-12);
}

TEST(Geometry2d, DiskInSectorIsTheNearestPointOfTheDiskInsideTheCone) {
  EXPECT_NEAR(*DiskInSector({0, 0}, 0, 0.2, {3, 0}, 0.5), 2.5, 1e-12);
  // Centre outside the cone, disk reaching into it: where the boundary ray enters.
  EXPECT_NEAR(*DiskInSector({0, 0}, 0, 0.2, {3, 1}, 0.5),
              *RayCircle({0, 0}, Direction(0.2), {3, 1}, 0.5), 1e-12);
  EXPECT_FALSE(DiskInSector({0, 0}, 0, 0.2, {3, 2}, 0.5).has_value());
  EXPECT_FALSE(DiskInSector({0, 0}, 0, 0.2, {-3, 0}, 0.5).has_value());
  EXPECT_DOUBLE_EQ(*DiskInSector({0, 0}, 0, 0.2, {0.1, 0}, 0.5), 0.0);  // inside it
}

}  // namespace
}  // namespace overwatch::sim::geo
