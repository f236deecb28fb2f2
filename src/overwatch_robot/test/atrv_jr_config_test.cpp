// The shipped ATRV-Jr config (config/robots/atrv_jr.yaml): its sonar ring is the seed's.
#include <cmath>

#include <gtest/gtest.h>

#include "overwatch/robot/robot_config.hpp"

namespace overwatch::robot {
namespace {

using Side = SonarSide;

const RobotConfig& AtrvJr() {
  static const RobotConfig config = LoadRobotConfig(OVERWATCH_ROBOTS_DIR "/atrv_jr.yaml");
  return config;
}
const SonarLayout& Layout() { return AtrvJr().sonar; }
Side SideOf(int index) { return Layout().SideOf(index); }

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
  EXPECT_EQ(Layout().mounts[i].side, SeedSideOf(i)) << "sonar " << i;
}

TEST_P(EverySonar, SitsOnTheBodyOutlineAndLooksOutwards) {
  const SonarMount& m = Layout().mounts[GetParam()];
  const double half_length = AtrvJr().base.length_m / 2;  // 0.40
  const double half_width = AtrvJr().base.width_m / 2;    // 0.275
  EXPECT_LE(std::abs(m.x_m), half_length + 1e-12);
  EXPECT_LE(std::abs(m.y_m), half_width + 1e-12);
  const bool on_end_face = std::abs(std::abs(m.x_m) - half_length) < 1e-12;
  const bool on_side_face = std::abs(std::abs(m.y_m) - half_width) < 1e-12;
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
  for (const SonarMount& m : Layout().mounts) ++counts[static_cast<int>(m.side)];
  EXPECT_EQ(counts[static_cast<int>(Side::kFront)], 5);
  EXPECT_EQ(counts[static_cast<int>(Side::kRear)], 2);
  EXPECT_EQ(counts[static_cast<int>(Side::kLeft)], 5);
  EXPECT_EQ(counts[static_cast<int>(Side::kRight)], 5);
}

TEST(SonarLayout, NumberingRunsClockwiseFromTheRear) {
  // Seen from above, clockwise = decreasing bearing of the mount position, starting near pi.
  double previous = 4.0;  // above any atan2 result
  for (int i = 0; i < kNumSonars; ++i) {
    double bearing = std::atan2(Layout().mounts[i].y_m, Layout().mounts[i].x_m);
    if (i == kNumSonars - 1) bearing = bearing < 0 ? bearing : bearing - 2 * M_PI;
    EXPECT_LT(bearing, previous) << "sonar " << i;
    previous = bearing;
  }
  EXPECT_GT(Layout().mounts[0].y_m, 0);   // rear, left of centre
  EXPECT_LT(Layout().mounts[16].y_m, 0);  // rear, right of centre
}

TEST(SonarLayout, SideNames) {
  EXPECT_EQ(to_string(Side::kFront), "front");
  EXPECT_EQ(to_string(Side::kRear), "rear");
  EXPECT_EQ(to_string(Side::kLeft), "left");
  EXPECT_EQ(to_string(Side::kRight), "right");
}

// The values the simulator and the behavior used before the config existed (core's
// kSonarLayout table and the sim's defaults), bit for bit: the config changes no mission.
TEST(AtrvJrConfig, KeepsTheCalibrationBitForBit) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const RobotConfig& c = AtrvJr();
  EXPECT_EQ(c.model, "ATRV-Jr");
  EXPECT_EQ(Layout().mounts[0].yaw_rad, 170 * kDeg);
  EXPECT_EQ(Layout().mounts[7].yaw_rad, 15 * kDeg);
  EXPECT_EQ(Layout().mounts[15].yaw_rad, -120 * kDeg);
  EXPECT_EQ(Layout().mounts[0].x_m, -0.40);
  EXPECT_EQ(Layout().mounts[1].y_m, 0.275);
  EXPECT_EQ(Layout().beam_width_rad, 0.4363);
  EXPECT_EQ(Layout().min_range_m, 0.15);
  EXPECT_EQ(Layout().max_range_m, 5.0);
  EXPECT_EQ(c.camera.hfov_rad, 1.0472);
  EXPECT_EQ(c.camera.width_px, 320);
  EXPECT_EQ(c.camera.height_px, 240);
  EXPECT_EQ(c.camera.mount_height_m, 0.50);
  EXPECT_EQ(c.camera.pan_max_rad, 2.8);
  EXPECT_EQ(c.base.radius_m, 0.40);
  EXPECT_EQ(c.base.max_speed_mps, 0.5);
  EXPECT_TRUE(c.ladar.fitted);
  EXPECT_EQ(c.ladar.beams, 181);
  EXPECT_EQ(c.ladar.fov_rad, 3.14159265358979);
  EXPECT_EQ(c.ladar.mount_forward_m, 0.20);
}

}  // namespace
}  // namespace overwatch::robot
