#include "overwatch/core/vision/bearing.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace overwatch::vision {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(BearingTest, WrapAngleIsHalfOpenAtMinusPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(3 * kPi), kPi);
  EXPECT_NEAR(WrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(2 * kPi + 0.25), 0.25, 1e-12);
  for (double a = -40.0; a <= 40.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-9);  // same direction
  }
  EXPECT_TRUE(std::isnan(WrapAngle(INFINITY)));
}

TEST(BearingTest, PixelToAngleIsAPinholeCentredOnTheImage) {
  const CameraModel camera;  // 320 px, 60 deg
  EXPECT_DOUBLE_EQ(PixelToAngle(159.5, camera), 0.0);
  EXPECT_NEAR(PixelToAngle(-0.5, camera), camera.hfov_rad / 2, 1e-12);   // left edge: +
  EXPECT_NEAR(PixelToAngle(319.5, camera), -camera.hfov_rad / 2, 1e-12); // right edge: -
  EXPECT_GT(PixelToAngle(100, camera), PixelToAngle(101, camera));
  // A quarter of the way from the centre is not a quarter of the angle (tangent model).
  const double f = 160 / std::tan(camera.hfov_rad / 2);
  EXPECT_NEAR(PixelToAngle(79.5, camera), std::atan(80 / f), 1e-12);
}

TEST(BearingTest, AngleToPixelInvertsPixelToAngle) {
  CameraModel camera;
  camera.width_px = 640;
  camera.hfov_rad = 1.2;
  for (double x = -200; x < 900; x += 17.25) {
    EXPECT_NEAR(AngleToPixel(PixelToAngle(x, camera), camera), x, 1e-9);
  }
  EXPECT_EQ(AngleToPixel(kPi / 2, camera), -INFINITY);
  EXPECT_EQ(AngleToPixel(-2.0, camera), INFINITY);
}

TEST(BearingTest, BearingsWrapAround) {
  EXPECT_NEAR(LocalBearing(DegToRad(170), DegToRad(20)), DegToRad(-170), 1e-12);
  EXPECT_NEAR(AbsoluteBearing(DegToRad(-170), DegToRad(-30)), DegToRad(160), 1e-12);
  EXPECT_NEAR(AbsoluteBearing(DegToRad(90), DegToRad(90)), kPi, 1e-12);
  EXPECT_NEAR(AngleDifference(DegToRad(-179), DegToRad(179)), DegToRad(2), 1e-12);
  EXPECT_NEAR(AngleDifference(DegToRad(179), DegToRad(-179)), DegToRad(-2), 1e-12);
  EXPECT_NEAR(RadToDeg(DegToRad(123.4)), 123.4, 1e-12);
  EXPECT_DOUBLE_EQ(DegToRad(180), kPi);
}

TEST(BearingTest, CameraModelValidateNamesTheField) {
  EXPECT_NO_THROW(CameraModel{}.Validate());
  CameraModel c;
  c.width_px = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = CameraModel{};
  c.hfov_rad = kPi;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::vision
