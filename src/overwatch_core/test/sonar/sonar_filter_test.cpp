#include "overwatch/core/sonar/sonar_filter.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "robot_fixture.hpp"

namespace overwatch::sonar {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

const robot::SonarLayout& FilterLayout() { return AtrvJrConfig().sonar; }

// The seed's filter on the ATRV-Jr ring: its echo interval, five samples.
SonarFilterOptions FilterDefaults() {
  SonarFilterOptions options;
  options.sonar = SonarOptions::Of(FilterLayout());
  return options;
}

// A ring whose only echo is the front centre sonar (index 8) at range_m.
robot::SonarRing FrontAt(double range_m) {
  robot::SonarRing ring;
  ring.fill(kInfinity);
  ring[8] = range_m;
  return ring;
}

TEST(SonarFilter, EmptyFilterReportsNothing) {
  const SonarFilter filter(FilterLayout(), FilterDefaults());
  const FilteredSonar out = filter.Current();
  EXPECT_EQ(out.samples, 0u);
  EXPECT_EQ(out.nearest_m, kInfinity);
  EXPECT_EQ(out.closing_rate_mps, 0);
}

TEST(SonarFilter, AveragesTheLastFiveSamples) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  for (int k = 1; k <= 7; ++k) ASSERT_TRUE(filter.Add(FrontAt(k * 0.5), k * 0.1));
  const FilteredSonar out = filter.Current();
  EXPECT_EQ(out.samples, 5u);
  EXPECT_DOUBLE_EQ(out.smoothed.front_m, (1.5 + 2.0 + 2.5 + 3.0 + 3.5) / 5);
  EXPECT_DOUBLE_EQ(out.nearest_m, out.smoothed.front_m);
  EXPECT_EQ(out.smoothed.left_m, kInfinity);
}

TEST(SonarFilter, WindowLengthIsAnOption) {
  SonarFilterOptions options = FilterDefaults();
  options.window = 2;
  SonarFilter filter(FilterLayout(), options);
  for (int k = 1; k <= 4; ++k) filter.Add(FrontAt(k), k);
  EXPECT_EQ(filter.Current().samples, 2u);
  EXPECT_DOUBLE_EQ(filter.Current().smoothed.front_m, 3.5);
}

TEST(SonarFilter, NoEchoAndMaxRangeReadingsDoNotEnterTheMean) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  const double readings[] = {1.0, kInfinity, 5.0, kNotANumber, 1.2, -3.0, 0.05, 9.0};
  double t = 0;
  for (double r : readings) filter.Add(FrontAt(r), t += 0.1);
  // The window holds the last five: kNotANumber, 1.2, -3.0, 0.05, 9.0 -> only 1.2 is an echo.
  EXPECT_DOUBLE_EQ(filter.Current().smoothed.front_m, 1.2);
}

TEST(SonarFilter, OutlierReadingsAreRejectedAmongGoodOnes) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  const double readings[] = {2.0, 5.0, 2.2, 25.0, 2.4};  // max-range and beyond in between
  double t = 0;
  for (double r : readings) filter.Add(FrontAt(r), t += 0.1);
  EXPECT_NEAR(filter.Current().smoothed.front_m, 2.2, 1e-12);
}

TEST(SonarFilter, SideWithoutAnyEchoInTheWindowIsInfinite) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  for (int k = 0; k < 5; ++k) filter.Add(FrontAt(kInfinity), k);
  const FilteredSonar out = filter.Current();
  EXPECT_EQ(out.samples, 5u);
  EXPECT_EQ(out.smoothed.front_m, kInfinity);
  EXPECT_EQ(out.nearest_m, kInfinity);
  EXPECT_EQ(out.closing_rate_mps, 0);
}

TEST(SonarFilter, ClosingRateOnAnApproachingRamp) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  for (int k = 0; k < 8; ++k) filter.Add(FrontAt(3.0 - 0.3 * (k * 0.1)), k * 0.1);
  EXPECT_NEAR(filter.Current().closing_rate_mps, -0.3, 1e-9);
}

TEST(SonarFilter, OpeningRateOnARecedingRampWithUnevenSpacing) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  const double times[] = {0.0, 0.07, 0.2, 0.21, 0.5};
  for (double t : times) filter.Add(FrontAt(1.0 + 0.8 * t), t);
  EXPECT_NEAR(filter.Current().closing_rate_mps, 0.8, 1e-9);
}

TEST(SonarFilter, RateSkipsSamplesWithoutAnEcho) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  filter.Add(FrontAt(2.0), 0.0);
  filter.Add(FrontAt(kInfinity), 0.1);
  filter.Add(FrontAt(1.6), 0.2);
  EXPECT_NEAR(filter.Current().closing_rate_mps, -2.0, 1e-9);
}

TEST(SonarFilter, RateNeedsTwoSamplesWithAnEcho) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  filter.Add(FrontAt(2.0), 0.0);
  EXPECT_EQ(filter.Current().closing_rate_mps, 0);
  filter.Add(FrontAt(kInfinity), 0.1);
  EXPECT_EQ(filter.Current().closing_rate_mps, 0);
}

TEST(SonarFilter, RateFollowsTheNearestSideSampleBySample) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  robot::SonarRing ring = FrontAt(kInfinity);
  ring[3] = 1.0;  // left, constant
  filter.Add(ring, 0.0);
  ring[8] = 0.8;  // front appears nearer: nearest drops from 1.0 to 0.8 in 0.1 s
  filter.Add(ring, 0.1);
  EXPECT_NEAR(filter.Current().closing_rate_mps, -2.0, 1e-9);
  EXPECT_DOUBLE_EQ(filter.Current().smoothed.left_m, 1.0);
}

TEST(SonarFilter, OutOfOrderAndRepeatedTimestampsAreIgnored) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  EXPECT_TRUE(filter.Add(FrontAt(1.0), 1.0));
  EXPECT_TRUE(filter.Add(FrontAt(1.1), 2.0));
  EXPECT_FALSE(filter.Add(FrontAt(0.2), 1.5));   // older than the newest
  EXPECT_FALSE(filter.Add(FrontAt(0.2), 2.0));   // same time as the newest
  EXPECT_FALSE(filter.Add(FrontAt(0.2), kNotANumber));  // no time at all
  const FilteredSonar out = filter.Current();
  EXPECT_EQ(out.samples, 2u);
  EXPECT_DOUBLE_EQ(out.smoothed.front_m, 1.05);
  EXPECT_NEAR(out.closing_rate_mps, 0.1, 1e-12);
  EXPECT_TRUE(filter.Add(FrontAt(1.2), 3.0));
  EXPECT_EQ(filter.Current().samples, 3u);
}

TEST(SonarFilter, ResetEmptiesTheWindowAndAcceptsEarlierTimes) {
  SonarFilter filter(FilterLayout(), FilterDefaults());
  filter.Add(FrontAt(1.0), 10.0);
  filter.Reset();
  EXPECT_EQ(filter.Current().samples, 0u);
  EXPECT_TRUE(filter.Add(FrontAt(2.0), 1.0));
  EXPECT_DOUBLE_EQ(filter.Current().nearest_m, 2.0);
}

TEST(SonarFilterOptions, RejectsBadValuesNamingTheField) {
  SonarFilterOptions options = FilterDefaults();
  options.window = 0;
  EXPECT_THAT([&] { SonarFilter f(FilterLayout(), options); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("window")));
  options.window = 5;
  options.sonar.max_range_m = kNotANumber;
  EXPECT_THAT([&] { SonarFilter f(FilterLayout(), options); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("max_range_m")));
}

}  // namespace
}  // namespace overwatch::sonar
