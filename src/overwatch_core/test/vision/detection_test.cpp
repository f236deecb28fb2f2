#include "overwatch/core/vision/detection.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace overwatch::vision {
namespace {

TEST(DetectionTest, ScaleIsTheGeometricMeanOfTheAxisRatios) {
  EXPECT_DOUBLE_EQ(ScaleForImage({320, 240}), 1.0);
  EXPECT_DOUBLE_EQ(ScaleForImage({640, 480}), 2.0);
  EXPECT_DOUBLE_EQ(ScaleForImage({160, 120}), 0.5);
  EXPECT_DOUBLE_EQ(ScaleForImage({640, 240}), std::sqrt(2.0));
}

TEST(DetectionTest, ScaledLengthsAndCountsRoundAndStayPositive) {
  EXPECT_EQ(ScalePx(5, {640, 480}), 10);
  EXPECT_EQ(ScalePx(20, {320, 240}), 20);
  EXPECT_EQ(ScalePx(5, {160, 120}), 3);  // 2.5 rounds away from zero
  EXPECT_EQ(ScalePx(1, {32, 24}), 1);    // never 0
  EXPECT_EQ(ScaleCount(40, {640, 480}), 160);
  EXPECT_EQ(ScaleCount(30, {160, 120}), 8);  // 7.5
  EXPECT_EQ(ScaleCount(1, {32, 24}), 1);
}

TEST(DetectionTest, ToStringNamesTheSeedConstants) {
  EXPECT_EQ(to_string(DetectionStatus::kFound), "Found");
  EXPECT_EQ(to_string(DetectionStatus::kNotEnoughPixels), "NotEnoughPixels");
}

}  // namespace
}  // namespace overwatch::vision
