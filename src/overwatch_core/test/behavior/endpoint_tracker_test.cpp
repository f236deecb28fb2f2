#include "overwatch/core/behavior/endpoint_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace overwatch::behavior {
namespace {

TEST(EndpointTracker, EmptyUntilTheFirstSighting) {
  EndpointTracker t;
  EXPECT_FALSE(t.position());
  EXPECT_TRUE(std::isinf(t.sigma_m()));
}

TEST(EndpointTracker, AveragesNoisyRangesAndKeepsTheBearing) {
  std::mt19937 rng(7);
  std::normal_distribution<double> range_noise(0.0, 0.5);
  EndpointTracker t;
  for (int i = 0; i < 40; ++i) t.Observe({0, 0}, 0.0, 8.0 + range_noise(rng), false);
  ASSERT_TRUE(t.position());
  EXPECT_NEAR(t.position()->x(), 8.0, 0.25);
  EXPECT_NEAR(t.position()->y(), 0.0, 0.02);
}

TEST(EndpointTracker, TwoViewpointsPinTheRangeDown) {
  EndpointTracker t;
  const Eigen::Vector2d target(6.0, 3.0);
  for (const Eigen::Vector2d& from : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 6)}) {
    const Eigen::Vector2d d = target - from;
    t.Observe(from, std::atan2(d.y(), d.x()), d.norm() * 1.15, false);  // ranges 15 % long
  }
  EXPECT_NEAR(t.position()->x(), 6.0, 0.4);
  EXPECT_NEAR(t.position()->y(), 3.0, 0.1);
}

TEST(EndpointTracker, RejectsAnOutlierThenRestartsOnPersistentDisagreement) {
  EndpointTracker t;
  for (int i = 0; i < 10; ++i) t.Observe({0, 0}, 0.0, 5.0, false);
  EXPECT_FALSE(t.Observe({0, 0}, 1.0, 5.0, false));
  EXPECT_NEAR(t.position()->y(), 0.0, 1e-6);
  for (int i = 0; i < 10; ++i) t.Observe({0, 0}, 1.0, 5.0, false);
  EXPECT_NEAR(t.position()->y(), 5.0 * std::sin(1.0), 0.05);
}

TEST(EndpointTracker, ASeedIsAnEstimateWithoutSightingsOnlyWhileThereIsNone) {
  EndpointTracker t;
  ASSERT_TRUE(t.Seed({10.0, 1.0}, 1.0));
  ASSERT_TRUE(t.position());
  EXPECT_EQ(*t.position(), Eigen::Vector2d(10.0, 1.0));
  EXPECT_NEAR(t.sigma_m(), 1.0, 1e-12);
  EXPECT_EQ(t.sightings(), 0);
  EXPECT_TRUE(t.Seed({10.0, 0.5}, 1.0));  // a newer prior replaces the last
  EXPECT_EQ(*t.position(), Eigen::Vector2d(10.0, 0.5));
  // Own sightings (precise in bearing) pull it onto the true spot, (10, 0).
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(t.Observe({0, 0}, 0.0, 10.0, false));
  EXPECT_EQ(t.sightings(), 5);
  EXPECT_NEAR(t.position()->y(), 0.0, 0.05);
  EXPECT_NEAR(t.position()->x(), 10.0, 0.3);
  EXPECT_FALSE(t.Seed({0.0, 5.0}, 1.0));  // after an own sighting no prior is taken
  EndpointTracker seen;
  seen.Observe({0, 0}, 0.0, 10.0, false);
  EXPECT_FALSE(seen.Seed({0.0, 5.0}, 1.0));  // an own sighting is never replaced by a seed
  EXPECT_NEAR(seen.position()->y(), 0.0, 1e-9);
}

TEST(EndpointTracker, DrivingGrowsTheUncertainty) {
  EndpointTracker t;
  t.Observe({0, 0}, 0.0, 2.0, false);
  const double before = t.sigma_m();
  t.Predict(5.0);
  EXPECT_GT(t.sigma_m(), before);
}

}  // namespace
}  // namespace overwatch::behavior
