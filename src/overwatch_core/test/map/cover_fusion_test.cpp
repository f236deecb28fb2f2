#include "overwatch/core/map/cover_fusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace overwatch::map {
namespace {

// A noisy sighting of the stretch [t0, t1] of the wall from p to q, seen from `eye`: ends moved
// across the line by range-dependent noise and along it by a few centimetres.
CoverSighting See(const std::string& robot, const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                  double t0, double t1, const Eigen::Vector2d& eye, std::mt19937& rng,
                  bool cut0 = false, bool cut1 = false) {
  const Eigen::Vector2d dir = (q - p).normalized();
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const Eigen::Vector2d a = p + t0 * dir;
  const Eigen::Vector2d b = p + t1 * dir;
  const double range = std::min((a - eye).norm(), (b - eye).norm());
  const CoverFusionOptions options;
  std::normal_distribution<double> across(0.0, options.SigmaM(range));
  std::normal_distribution<double> along(0.0, 0.03);
  CoverSighting s;
  s.robot = robot;
  s.stamp_ns = 1;
  s.a = a + across(rng) * normal + along(rng) * dir;
  s.b = b + across(rng) * normal + along(rng) * dir;
  s.a_cut = cut0;
  s.b_cut = cut1;
  s.range_m = range;
  return s;
}

double DistanceToSegment(const Eigen::Vector2d& p, const CoverSegment& s) {
  const Eigen::Vector2d d = s.b - s.a;
  const double t = std::clamp(d.dot(p - s.a) / d.squaredNorm(), 0.0, 1.0);
  return (s.a + t * d - p).norm();
}

TEST(CoverFusion, NoisyPiecesFromThreeRobotsFuseIntoTheWall) {
  std::mt19937 rng(7);
  const Eigen::Vector2d p(1, 2), q(4, 3);  // a 3.16 m wall at an angle
  const double length = (q - p).norm();
  CoverFusion fusion;
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(fusion.Add(See("r1", p, q, 0, length, {0, -1}, rng)), CoverOutcome::kFused);
    EXPECT_EQ(fusion.Add(See("r2", p, q, 0, length, {3, 0}, rng)), CoverOutcome::kFused);
    // r3 sees only the part from the middle to q: its other end runs into the image border.
    EXPECT_EQ(fusion.Add(See("r3", p, q, 1.5, length, {5, 0}, rng, true)), CoverOutcome::kFused);
  }
  const auto& segments = fusion.Segments();
  ASSERT_EQ(segments.size(), 1u);
  const CoverSegment& s = segments[0];
  const Eigen::Vector2d lo = s.a.x() < s.b.x() ? s.a : s.b;
  const Eigen::Vector2d hi = s.a.x() < s.b.x() ? s.b : s.a;
  EXPECT_LT((lo - p).norm(), 0.1);
  EXPECT_LT((hi - q).norm(), 0.1);
  EXPECT_FALSE(s.a_cut);
  EXPECT_FALSE(s.b_cut);
  EXPECT_EQ(s.sightings, 30);
  EXPECT_EQ(s.robots, (std::vector<std::string>{"r1", "r2", "r3"}));
  EXPECT_GT(s.sigma_m, 0);
  EXPECT_LT(s.sigma_m, CoverFusionOptions{}.SigmaM(3.0));
}

TEST(CoverFusion, PiecesOfOneWallFromDifferentViewsJoin) {
  std::mt19937 rng(3);
  const Eigen::Vector2d p(0, 0), q(5, 0);
  CoverFusion fusion;
  fusion.Add(See("r1", p, q, 0, 2.5, {1, -2}, rng, false, true));   // left half, right end cut
  fusion.Add(See("r2", p, q, 2.3, 5, {4, -2}, rng, true, false));   // right half, left end cut
  const auto& segments = fusion.Segments();
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_NEAR(segments[0].length_m(), 5.0, 0.15);
  EXPECT_FALSE(segments[0].a_cut);
  EXPECT_FALSE(segments[0].b_cut);
}

TEST(CoverFusion, AnEndSeenOnlyAtTheImageBorderStaysCut) {
  std::mt19937 rng(4);
  const Eigen::Vector2d p(0, 0), q(4, 0);
  CoverFusion fusion;
  fusion.Add(See("r1", p, q, 0, 2, {0, -2}, rng, false, true));
  fusion.Add(See("r2", p, q, 0, 3, {0, -3}, rng, false, true));
  const auto& segments = fusion.Segments();
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_FALSE(segments[0].a_cut);
  EXPECT_TRUE(segments[0].b_cut);
  EXPECT_NEAR(segments[0].b.x(), 3.0, 0.15);  // as far as the wall was seen to go
}

TEST(CoverFusion, AnEndHiddenByAnotherWallDoesNotShortenTheSegment) {
  std::mt19937 rng(5);
  const Eigen::Vector2d p(0, 0), q(4, 0);
  CoverFusion fusion;
  fusion.Add(See("r1", p, q, 0, 4, {2, -2}, rng));
  fusion.Add(See("r2", p, q, 0, 2.5, {1, -2}, rng));  // looks like an end at 2.5: occluded
  const auto& segments = fusion.Segments();
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_NEAR(std::max(segments[0].a.x(), segments[0].b.x()), 4.0, 0.15);
}

TEST(CoverFusion, ParallelWallsACorridorApartAndACornerStaySeparate) {
  std::mt19937 rng(6);
  CoverFusion fusion;
  for (int k = 0; k < 5; ++k) {
    fusion.Add(See("r1", {0, 0}, {3, 0}, 0, 3, {1.5, -2}, rng));
    fusion.Add(See("r2", {0, 1.2}, {3, 1.2}, 0, 3, {1.5, 3}, rng));   // 1.2 m corridor
    fusion.Add(See("r3", {3.2, 0}, {3.2, 2}, 0, 2, {5, 1}, rng));     // corner-ish, across
    fusion.Add(See("r1", {4, 0}, {6, 0}, 0, 2, {5, -2}, rng));        // same line, 1 m further
  }
  const auto& segments = fusion.Segments();
  ASSERT_EQ(segments.size(), 4u);
  for (const CoverSegment& s : segments) EXPECT_EQ(s.sightings, 5);
}

TEST(CoverFusion, SegmentsDoNotDependOnTheOrderOfSightings) {
  std::mt19937 rng(8);
  std::vector<CoverSighting> all;
  for (int k = 0; k < 6; ++k) {
    all.push_back(See("r1", {0, 0}, {3, 0}, 0, 1.8, {1, -2}, rng, false, true));
    all.push_back(See("r2", {0, 0}, {3, 0}, 1.2, 3, {2, -2}, rng, true, false));
    all.push_back(See("r2", {2, 2}, {2, 4}, 0, 2, {0, 3}, rng));
  }
  const CoverFusionOptions options;
  const auto reference = FuseCover(all, options);
  std::shuffle(all.begin(), all.end(), rng);
  const auto shuffled = FuseCover(all, options);
  ASSERT_EQ(reference.size(), 2u);
  ASSERT_EQ(shuffled.size(), reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    EXPECT_LT((reference[i].a - shuffled[i].a).norm(), 1e-9);
    EXPECT_LT((reference[i].b - shuffled[i].b).norm(), 1e-9);
    EXPECT_EQ(reference[i].sightings, shuffled[i].sightings);
  }
  EXPECT_LT(DistanceToSegment({1.5, 0}, reference[0]), 0.1);
}

TEST(CoverFusion, BadSightingsAreRejectedWithTheirReason) {
  CoverFusion fusion;
  CoverSighting s{"r1", 0, {0, 0}, {1, 0}, false, false, 2.0};
  EXPECT_EQ(fusion.Add(s), CoverOutcome::kFused);
  CoverSighting bad = s;
  bad.robot = "";
  EXPECT_EQ(fusion.Add(bad), CoverOutcome::kInvalid);
  bad = s;
  bad.b.x() = std::nan("");
  EXPECT_EQ(fusion.Add(bad), CoverOutcome::kInvalid);
  bad = s;
  bad.range_m = 0;
  EXPECT_EQ(fusion.Add(bad), CoverOutcome::kInvalid);
  bad = s;
  bad.range_m = 20;
  EXPECT_EQ(fusion.Add(bad), CoverOutcome::kTooFar);
  bad = s;
  bad.b = bad.a;
  EXPECT_EQ(fusion.Add(bad), CoverOutcome::kTooShort);
  EXPECT_EQ(fusion.size(), 1u);
  EXPECT_EQ(fusion.Segments().size(), 1u);
}

TEST(CoverFusion, KeepsAtMostMaxSightingsDroppingTheOldest) {
  CoverFusionOptions options;
  options.max_sightings = 2;
  CoverFusion fusion(options);
  fusion.Add({"r1", 1, {0, 0}, {1, 0}, false, false, 2.0});
  fusion.Add({"r1", 2, {0, 5}, {1, 5}, false, false, 2.0});
  fusion.Add({"r1", 3, {0, 9}, {1, 9}, false, false, 2.0});
  ASSERT_EQ(fusion.Segments().size(), 2u);
  for (const CoverSegment& s : fusion.Segments()) EXPECT_GT(s.a.y(), 1.0);
}

TEST(CoverFusion, InvalidOptionsThrowNamingTheField) {
  CoverFusionOptions options;
  options.max_angle_rad = 2.0;
  try {
    CoverFusion fusion(options);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_angle_rad"), std::string::npos);
  }
}

}  // namespace
}  // namespace overwatch::map
