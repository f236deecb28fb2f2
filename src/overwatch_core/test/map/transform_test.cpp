#include "overwatch/core/geometry/transform.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace overwatch::geometry {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(0), 0);
  EXPECT_DOUBLE_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-1.5 * M_PI), 0.5 * M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(2 * M_PI + 0.25), 0.25, 1e-12);
}

TEST(TransformPoint, RotatesThenTranslates) {
  const Pose2D pose{1.0, 2.0, M_PI / 2};
  const Eigen::Vector2d p = TransformPoint(pose, {1.0, 0.5});  // 1 m ahead, 0.5 m left
  EXPECT_NEAR(p.x(), 0.5, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Compose, PlacesAMountedSensor) {
  const Pose2D robot{-1.0, 0.0, M_PI};
  const Pose2D sensor = Compose(robot, Pose2D{0.4, 0.1, M_PI / 2});
  EXPECT_NEAR(sensor.x_m, -1.4, 1e-12);
  EXPECT_NEAR(sensor.y_m, -0.1, 1e-12);
  EXPECT_NEAR(sensor.yaw_rad, -M_PI / 2, 1e-12);
}

TEST(IsFinite, ChecksEveryField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(IsFinite(Pose2D{1, 2, 3}));
  EXPECT_FALSE(IsFinite(Pose2D{nan, 0, 0}));
  EXPECT_FALSE(IsFinite(Pose2D{0, std::numeric_limits<double>::infinity(), 0}));
  EXPECT_FALSE(IsFinite(Pose2D{0, 0, nan}));
}

}  // namespace
}  // namespace overwatch::geometry
