#include "overwatch/core/sonar/sonar_layout.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace overwatch::sonar {
namespace {

// The seed's grouping (ARL-MR-589 3.2.1), written out independently of the layout table.
Side SeedSideOf(int index) {
  if (index == 0 || index == 16) return Side::kRear;
  if (index >= 1 && index <= 5) return Side::kLeft;
  if (index >= 6 && index <= 10) return Side::kFront;
  return Side::kRight;
}

class EverySonar : public ::testing::TestWithParam<int> {};

TEST_P(EverySonar, LandsOnTheSeedsSide) {
  const int i = GetParam();
  EXPECT_EQ(SideOf(i), SeedSideOf(i)) << "sonar " << i;
  EXPECT_EQ(kSonarLayout[i].side, SeedSideOf(i)) << "sonar " << i;
}

TEST_P(EverySonar, SitsOnTheBodyOutlineAndLooksOutwards) {
  const SonarMount& m = kSonarLayout[GetParam()];
  EXPECT_LE(std::abs(m.x_m), 0.40 + 1e-12);
  EXPECT_LE(std::abs(m.y_m), 0.275 + 1e-12);
  const bool on_end_face = std::abs(std::abs(m.x_m) - 0.40) < 1e-12;
  const bool on_side_face = std::abs(std::abs(m.y_m) - 0.275) < 1e-12;
  EXPECT_TRUE(on_end_face || on_side_face);
  // The beam axis points away from the body centre.
  EXPECT_GT(m.x_m * std::cos(m.yaw_rad) + m.y_m * std::sin(m.yaw_rad), 0);
}

INSTANTIATE_TEST_SUITE_P(AllSeventeen, EverySonar, ::testing::Range(0, kNumSonars));

TEST(SonarLayout, BoundariesBetweenSides) {
  EXPECT_EQ(SideOf(0), Side::kRear);
  EXPECT_EQ(SideOf(1), Side::kLeft);
  EXPECT_EQ(SideOf(5), Side::kLeft);
  EXPECT_EQ(SideOf(6), Side::kFront);
  EXPECT_EQ(SideOf(10), Side::kFront);
  EXPECT_EQ(SideOf(11), Side::kRight);
  EXPECT_EQ(SideOf(15), Side::kRight);
  EXPECT_EQ(SideOf(16), Side::kRear);
}

TEST(SonarLayout, SideCountsMatchTheSeed) {
  int counts[4] = {0, 0, 0, 0};
  for (const SonarMount& m : kSonarLayout) ++counts[static_cast<int>(m.side)];
  EXPECT_EQ(counts[static_cast<int>(Side::kFront)], 5);
  EXPECT_EQ(counts[static_cast<int>(Side::kRear)], 2);
  EXPECT_EQ(counts[static_cast<int>(Side::kLeft)], 5);
  EXPECT_EQ(counts[static_cast<int>(Side::kRight)], 5);
}

TEST(SonarLayout, NumberingRunsClockwiseFromTheRear) {
  // Seen from above, clockwise = decreasing bearing of the mount position, starting near pi.
  double previous = 4.0;  // above any atan2 result
  for (int i = 0; i < kNumSonars; ++i) {
    double bearing = std::atan2(kSonarLayout[i].y_m, kSonarLayout[i].x_m);
    if (i == kNumSonars - 1) bearing = bearing < 0 ? bearing : bearing - 2 * M_PI;
    EXPECT_LT(bearing, previous) << "sonar " << i;
    previous = bearing;
  }
  EXPECT_GT(kSonarLayout[0].y_m, 0);   // rear, left of centre
  EXPECT_LT(kSonarLayout[16].y_m, 0);  // rear, right of centre
}

TEST(SonarLayout, SideNames) {
  EXPECT_EQ(to_string(Side::kFront), "front");
  EXPECT_EQ(to_string(Side::kRear), "rear");
  EXPECT_EQ(to_string(Side::kLeft), "left");
  EXPECT_EQ(to_string(Side::kRight), "right");
}

}  // namespace
}  // namespace overwatch::sonar
