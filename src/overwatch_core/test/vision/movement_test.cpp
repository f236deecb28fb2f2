#include "overwatch/core/vision/movement.hpp"

#include <cmath>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

using testing::FillRect;
using ::testing::HasSubstr;

const cv::Size kReference(320, 240);

// The arena with a panel and a cover wall; an intruder (green block) at intruder_x if >= 0.
cv::Mat Scene(cv::Size size, int intruder_x, double light, double sigma, std::uint64_t seed) {
  const double s = size.width / 320.0;
  const auto r = [s](int x, int y, int w, int h) {
    return cv::Rect(cv::Point(static_cast<int>(x * s), static_cast<int>(y * s)),
                    cv::Size(static_cast<int>(w * s), static_cast<int>(h * s)));
  };
  cv::Mat rgb = testing::ArenaBackground(size, light);
  testing::DrawCheckerboard(rgb, r(40, 40, 48, 48), 4, light);
  FillRect(rgb, r(200, 60, 80, 100), testing::Shade(testing::kCoverYellow, light));
  if (intruder_x >= 0) {
    FillRect(rgb, r(intruder_x, 90, 30, 60), testing::Shade(testing::kIntruderGreen, light));
  }
  testing::AddNoise(rgb, sigma, seed);
  return rgb;
}

TEST(MovementTest, StaticSceneWithSensorNoiseIsNotMovement) {
  for (double sigma : {3.0, 10.0}) {
    const MovementEstimate m =
        LookForMovement(Scene(kReference, 120, 1.0, sigma, 1), Scene(kReference, 120, 1.0, sigma, 2));
    EXPECT_FALSE(m.detected) << "sigma " << sigma << " moving " << m.moving_pixels;
    // Two independent draws: per-channel differences of sigma * sqrt(2), so the mean of D is
    // sigma * sqrt(2) * 1.596 (the mean of a chi distribution with 3 degrees of freedom).
    EXPECT_NEAR(m.average_diff, sigma * std::sqrt(2.0) * 1.596, 0.1 * sigma);
    EXPECT_LT(m.max_bin_average_diff - m.average_diff, 3.0);
    if (sigma == 3.0) {
      EXPECT_EQ(m.moving_pixels, 0);
    }
  }
}

TEST(MovementTest, AMovingIntruderIsDetectedWhereItMoved) {
  // The block (30x60 at y 90) moves 12 px right: strips x 100..111 (uncovered) and 130..141
  // (newly covered) change.
  const MovementEstimate m =
      LookForMovement(Scene(kReference, 100, 1.0, 3.0, 3), Scene(kReference, 112, 1.0, 3.0, 4));
  ASSERT_TRUE(m.detected);
  EXPECT_NEAR(m.moving_pixels, 2 * 12 * 60, 40);
  EXPECT_NEAR(m.centroid.x, 120.5, 1.0);
  EXPECT_NEAR(m.centroid.y, 119.5, 1.0);
  EXPECT_GT(m.max_bin_average_diff, m.average_diff + 40);
}

TEST(MovementTest, AGlobalLightingChangeIsNotMovement) {
  const MovementEstimate m =
      LookForMovement(Scene(kReference, 120, 1.0, 3.0, 5), Scene(kReference, 120, 1.12, 3.0, 6));
  EXPECT_FALSE(m.detected);
  EXPECT_GT(m.average_diff, 10.0);  // everything changed a little
}

TEST(MovementTest, DistanceIsEquationOne) {
  const cv::Mat previous(kReference, CV_8UC3, cv::Scalar(100, 100, 100));
  const cv::Mat current(kReference, CV_8UC3, cv::Scalar(103, 104, 100));  // (3, 4, 0): D = 5
  const MovementEstimate m = LookForMovement(previous, current);
  EXPECT_DOUBLE_EQ(m.average_diff, 5.0);
  EXPECT_DOUBLE_EQ(m.max_bin_average_diff, 5.0);
  EXPECT_EQ(m.moving_pixels, 0);
  EXPECT_EQ(m.centroid, cv::Point2d(-1, -1));
  EXPECT_FALSE(m.detected);
}

TEST(MovementTest, MovingMeansStrictlyAboveTheDistance) {
  const cv::Mat previous(kReference, CV_8UC3, cv::Scalar(100, 100, 100));
  const cv::Mat exactly(kReference, CV_8UC3, cv::Scalar(136, 148, 100));  // D = 60
  const cv::Mat above(kReference, CV_8UC3, cv::Scalar(136, 148, 101));    // D^2 = 3601
  EXPECT_EQ(LookForMovement(previous, exactly).moving_pixels, 0);
  const MovementEstimate m = LookForMovement(previous, above);
  EXPECT_EQ(m.moving_pixels, 320 * 240);
  EXPECT_DOUBLE_EQ(m.centroid.x, 159.5);
  EXPECT_DOUBLE_EQ(m.centroid.y, 119.5);
  // Every bin changed alike: no bin stands out, so this is not movement.
  EXPECT_FALSE(m.detected);
}

TEST(MovementTest, ScalesWithResolution) {
  const cv::Size vga(640, 480);
  const MovementEstimate m =
      LookForMovement(Scene(vga, 100, 0.8, 3.0, 7), Scene(vga, 112, 0.8, 3.0, 8));
  ASSERT_TRUE(m.detected);
  EXPECT_NEAR(m.moving_pixels, 4 * 2 * 12 * 60, 160);
  EXPECT_NEAR(m.centroid.x, 2 * 120.5 + 0.5, 2.0);
  EXPECT_NEAR(m.centroid.y, 2 * 119.5 + 0.5, 2.0);
}

TEST(MovementTest, RejectsMismatchedFramesAndBadOptions) {
  const cv::Mat a(kReference, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(LookForMovement(a, cv::Mat(120, 160, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(LookForMovement(a, cv::Mat(kReference, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(LookForMovement(cv::Mat(), a), std::invalid_argument);
  MovementOptions o;
  o.moving_distance = 0;
  try {
    LookForMovement(a, a, o);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("MovementOptions.moving_distance"));
  }
  o = MovementOptions{};
  o.bin_px = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = MovementOptions{};
  o.min_bin_average = -1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::vision
