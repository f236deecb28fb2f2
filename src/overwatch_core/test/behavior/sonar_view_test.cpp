#include "overwatch/core/behavior/sonar_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robot_fixture.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kMillisecond = 1'000'000;

robot::SonarRing Empty() {
  robot::SonarRing ring;
  ring.fill(kInf);
  return ring;
}

TEST(SonarView, AheadIsTheFrontCentreSonars) {
  SonarView view(AtrvJrConfig().sonar);
  robot::SonarRing ring = Empty();
  ring[8] = 1.2;
  ring[6] = 0.5;  // 30 degrees left: not "ahead"
  view.Update(ring, 0);
  EXPECT_DOUBLE_EQ(view.ahead_m(), 1.2);
  EXPECT_DOUBLE_EQ(view.nearest_m(), 0.5);
  EXPECT_DOUBLE_EQ(view.MinInSector(0.4, 0.6), 0.5);
}

TEST(SonarView, OneDropoutIsBridgedAndAStaleEchoExpires) {
  SonarView view(AtrvJrConfig().sonar, 0.3);
  robot::SonarRing ring = Empty();
  ring[8] = 0.9;
  view.Update(ring, 0);
  view.Update(Empty(), 100 * kMillisecond);
  EXPECT_DOUBLE_EQ(view.ahead_m(), 0.9);
  view.Update(Empty(), 400 * kMillisecond);
  EXPECT_TRUE(std::isinf(view.ahead_m()));
}

TEST(SonarView, ReadingsBelowTheMinimumAreNoEcho) {
  SonarView view(AtrvJrConfig().sonar);
  robot::SonarRing ring = Empty();
  ring[8] = 0.05;
  view.Update(ring, 0);
  EXPECT_TRUE(std::isinf(view.ahead_m()));
  EXPECT_EQ(view.check().status, sonar::Proximity::kSafe);
}

}  // namespace
}  // namespace overwatch::behavior
