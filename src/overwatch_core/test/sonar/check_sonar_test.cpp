#include "overwatch/core/sonar/check_sonar.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "robot_fixture.hpp"

namespace overwatch::sonar {
namespace {

using Side = robot::SonarSide;

const robot::SonarLayout& Layout() { return AtrvJrConfig().sonar; }
SonarOptions Defaults() { return SonarOptions::Of(Layout()); }
Side SideOf(int index) { return Layout().SideOf(index); }

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

robot::SonarRing NoEcho() {
  robot::SonarRing ring;
  ring.fill(kInf);
  return ring;
}

robot::SonarRing WithSide(Side side, double range_m, robot::SonarRing ring = NoEcho()) {
  for (int i = 0; i < robot::kNumSonars; ++i) {
    if (SideOf(i) == side) ring[i] = range_m;
  }
  return ring;
}

// Signed smallest difference a - b in (-pi, pi].
double AngleDiff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

TEST(GroupBySide, AllNoEchoGivesInfinityEverywhere) {
  const SideDistances d = GroupBySide(NoEcho(), Layout(), Defaults());
  EXPECT_EQ(d.front_m, kInf);
  EXPECT_EQ(d.rear_m, kInf);
  EXPECT_EQ(d.left_m, kInf);
  EXPECT_EQ(d.right_m, kInf);
  EXPECT_EQ(d.Min(), kInf);
}

TEST(GroupBySide, TakesTheMinimumOfEachSide) {
  robot::SonarRing ring = NoEcho();
  ring[6] = 2.0;
  ring[8] = 1.2;
  ring[10] = 3.0;
  ring[0] = 4.0;
  ring[16] = 0.9;
  ring[1] = 1.5;
  ring[5] = 1.4;
  ring[11] = 2.5;
  ring[15] = 2.2;
  const SideDistances d = GroupBySide(ring, Layout(), Defaults());
  EXPECT_DOUBLE_EQ(d.front_m, 1.2);
  EXPECT_DOUBLE_EQ(d.rear_m, 0.9);
  EXPECT_DOUBLE_EQ(d.left_m, 1.4);
  EXPECT_DOUBLE_EQ(d.right_m, 2.2);
  EXPECT_DOUBLE_EQ(d.Min(), 0.9);
  EXPECT_DOUBLE_EQ(d.Of(Side::kLeft), 1.4);
}

TEST(GroupBySide, EachSonarAloneReachesOnlyItsSide) {
  for (int i = 0; i < robot::kNumSonars; ++i) {
    robot::SonarRing ring = NoEcho();
    ring[i] = 1.0;
    const SideDistances d = GroupBySide(ring, Layout(), Defaults());
    for (Side side : {Side::kFront, Side::kRear, Side::kLeft, Side::kRight}) {
      EXPECT_EQ(d.Of(side), side == SideOf(i) ? 1.0 : kInf) << "sonar " << i;
    }
  }
}

TEST(GroupBySide, IgnoresReadingsThatAreNotEchoes) {
  const SonarOptions options = Defaults();  // min 0.15, max 5.0
  for (double bad : {kNaN, -kInf, kInf, -1.0, 0.0, 0.1, 5.0, 7.5}) {
    robot::SonarRing ring = NoEcho();
    ring[8] = bad;   // front
    ring[7] = 2.0;   // front, valid
    EXPECT_DOUBLE_EQ(GroupBySide(ring, Layout(), options).front_m, 2.0) << "reading " << bad;
    EXPECT_FALSE(IsEcho(bad, options)) << "reading " << bad;
  }
  EXPECT_TRUE(IsEcho(options.min_valid_m, options));
  EXPECT_TRUE(IsEcho(std::nextafter(options.max_range_m, 0.0), options));
}

TEST(CheckSonar, AllNoEchoIsSafeWithNoPreferredDirection) {
  const SonarCheck check = CheckSonar(NoEcho(), Layout(), Defaults());
  EXPECT_EQ(check.status, Proximity::kSafe);
  EXPECT_EQ(check.best_direction_rad, 0);
}

TEST(CheckSonar, NaNEverywhereIsSafe) {
  robot::SonarRing ring;
  ring.fill(kNaN);
  const SonarCheck check = CheckSonar(ring, Layout(), Defaults());
  EXPECT_EQ(check.status, Proximity::kSafe);
  EXPECT_EQ(check.nearest.Min(), kInf);
  EXPECT_EQ(check.best_direction_rad, 0);
}

TEST(CheckSonar, ExactlyAtTheThresholdIsSafe) {
  const SonarOptions options = Defaults();
  EXPECT_EQ(CheckSonar(WithSide(Side::kFront, options.safe_distance_m), Layout(), options).status,
            Proximity::kSafe);
  const double just_inside = std::nextafter(options.safe_distance_m, 0.0);
  EXPECT_EQ(CheckSonar(WithSide(Side::kFront, just_inside), Layout(), options).status,
            Proximity::kTooCloseFront);
}

TEST(CheckSonar, UsesTheConfiguredThreshold) {
  SonarOptions options = Defaults();
  options.safe_distance_m = 1.0;
  EXPECT_EQ(CheckSonar(WithSide(Side::kLeft, 0.9), Layout(), options).status, Proximity::kTooCloseLeft);
  EXPECT_EQ(CheckSonar(WithSide(Side::kLeft, 0.9), Layout(), Defaults()).status, Proximity::kSafe);
}

struct SideCase {
  Side side;
  Proximity expected;
  double away_rad;  // best direction for an obstacle along that whole side
};

class ObstacleOnOneSide : public ::testing::TestWithParam<SideCase> {};

TEST_P(ObstacleOnOneSide, ReportsThatSideAndPointsAway) {
  const SonarCheck check = CheckSonar(WithSide(GetParam().side, 0.3), Layout(), Defaults());
  EXPECT_EQ(check.status, GetParam().expected);
  EXPECT_DOUBLE_EQ(check.nearest.Of(GetParam().side), 0.3);
  EXPECT_NEAR(AngleDiff(check.best_direction_rad, GetParam().away_rad), 0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    EachSide, ObstacleOnOneSide,
    ::testing::Values(SideCase{Side::kFront, Proximity::kTooCloseFront, M_PI},
                      SideCase{Side::kRear, Proximity::kTooCloseRear, 0.0},
                      SideCase{Side::kLeft, Proximity::kTooCloseLeft, -M_PI / 2},
                      SideCase{Side::kRight, Proximity::kTooCloseRight, M_PI / 2}));

TEST(CheckSonar, SeveralSidesTooCloseReportsTheNearest) {
  robot::SonarRing ring = WithSide(Side::kFront, 0.30);
  ring = WithSide(Side::kRight, 0.20, ring);
  ring = WithSide(Side::kRear, 0.35, ring);
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).status, Proximity::kTooCloseRight);
  ring[12] = 0.5;  // one right sonar further does not change the right minimum
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).status, Proximity::kTooCloseRight);
  ring = WithSide(Side::kRight, 0.32, ring);
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).status, Proximity::kTooCloseFront);
}

TEST(CheckSonar, ExactTiesGoFrontRearLeftRight) {
  robot::SonarRing ring = WithSide(Side::kRight, 0.2);
  ring = WithSide(Side::kLeft, 0.2, ring);
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).status, Proximity::kTooCloseLeft);
  ring = WithSide(Side::kRear, 0.2, ring);
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).status, Proximity::kTooCloseRear);
  ring = WithSide(Side::kFront, 0.2, ring);
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).status, Proximity::kTooCloseFront);
}

TEST(CheckSonar, FrontAndLeftObstaclesSendItBackAndRight) {
  robot::SonarRing ring = WithSide(Side::kFront, 0.5);
  ring = WithSide(Side::kLeft, 0.5, ring);
  const double best = CheckSonar(ring, Layout(), Defaults()).best_direction_rad;
  EXPECT_LT(best, -M_PI / 2);
  EXPECT_GT(best, -M_PI);
}

TEST(CheckSonar, NearerObstaclesWeighMore) {
  robot::SonarRing ring = WithSide(Side::kLeft, 0.4);
  ring = WithSide(Side::kRight, 2.0, ring);
  EXPECT_NEAR(CheckSonar(ring, Layout(), Defaults()).best_direction_rad, -M_PI / 2, 1e-9);
}

TEST(CheckSonar, BalancedCorridorHasNoPreferredDirection) {
  robot::SonarRing ring = WithSide(Side::kLeft, 0.6);
  ring = WithSide(Side::kRight, 0.6, ring);
  EXPECT_EQ(CheckSonar(ring, Layout(), Defaults()).best_direction_rad, 0);
}

TEST(SonarOptions, OfALayoutIsTheSeedsWithItsRangeLimits) {
  const SonarOptions options = Defaults();
  EXPECT_DOUBLE_EQ(options.safe_distance_m, 15 * 0.0254);
  EXPECT_EQ(options.min_valid_m, Layout().min_range_m);
  EXPECT_EQ(options.max_range_m, Layout().max_range_m);
  EXPECT_NO_THROW(options.Validate());
  EXPECT_THROW(SonarOptions{}.Validate(), std::invalid_argument);  // no ranges without a layout
}

TEST(SonarOptions, RejectsBadValuesNamingTheField) {
  using ::testing::HasSubstr;
  auto message_of = [](SonarOptions o) -> std::string {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  SonarOptions o = Defaults();
  o.safe_distance_m = 0;
  EXPECT_THAT(message_of(o), HasSubstr("safe_distance_m"));
  o = Defaults();
  o.safe_distance_m = kNaN;
  EXPECT_THAT(message_of(o), HasSubstr("safe_distance_m"));
  o = Defaults();
  o.min_valid_m = -0.1;
  EXPECT_THAT(message_of(o), HasSubstr("min_valid_m"));
  o = Defaults();
  o.max_range_m = 0.1;  // below min_valid_m
  EXPECT_THAT(message_of(o), HasSubstr("min_valid_m"));
  o = Defaults();
  o.max_range_m = kInf;
  EXPECT_THAT(message_of(o), HasSubstr("max_range_m"));
  o = Defaults();
  o.safe_distance_m = 6.0;
  EXPECT_THAT(message_of(o), HasSubstr("safe_distance_m"));
}

TEST(Proximity, NamesAreTheSeeds) {
  EXPECT_EQ(to_string(Proximity::kSafe), "SAFE");
  EXPECT_EQ(to_string(Proximity::kTooCloseFront), "TooCloseFront");
  EXPECT_EQ(to_string(Proximity::kTooCloseRear), "TooCloseRear");
  EXPECT_EQ(to_string(Proximity::kTooCloseLeft), "TooCloseLeft");
  EXPECT_EQ(to_string(Proximity::kTooCloseRight), "TooCloseRight");
}

}  // namespace
}  // namespace overwatch::sonar
