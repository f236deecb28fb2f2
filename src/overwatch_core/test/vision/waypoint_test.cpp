#include "overwatch/core/vision/waypoint.hpp"

#include <stdexcept>
#include <string>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

using testing::ArenaBackground;
using testing::DrawCheckerboard;
using testing::FillRect;
using ::testing::HasSubstr;

const cv::Size kPanelReference(320, 240);

// A 4x4 panel (as the simulator draws it) on the arena background, with sensor noise.
cv::Mat PanelScene(cv::Size size, const cv::Rect& panel, double light, std::uint64_t seed) {
  cv::Mat rgb = ArenaBackground(size, light);
  DrawCheckerboard(rgb, panel, 4, light);
  testing::AddNoise(rgb, 3.0, seed);
  return rgb;
}

// Symmetric boards give a symmetric candidate set; the cell grid of the neighbourhood test can
// shift it by about a cell, so allow 2 px or 5 % of the panel.
double Tolerance(const cv::Rect& panel) { return std::max(2.0, 0.05 * panel.width); }

using PanelCase = std::tuple<int, cv::Point, double>;  // side px, top-left, light
class WayPointPanelTest : public ::testing::TestWithParam<PanelCase> {};

TEST_P(WayPointPanelTest, FindsThePanelCentre) {
  const auto [side, at, light] = GetParam();
  const cv::Rect panel(at, cv::Size(side, side));
  const WayPointEstimate e = FindWayPoint(PanelScene(kPanelReference, panel, light, 5));
  ASSERT_TRUE(e.found()) << to_string(e.status) << " hits " << e.total_hits;
  const cv::Point2d centre = testing::Centre(panel);
  EXPECT_NEAR(e.centroid.x, centre.x, Tolerance(panel));
  EXPECT_NEAR(e.centroid.y, centre.y, Tolerance(panel));
  // The best bin is one that overlaps the panel: its centroid lies on the panel.
  EXPECT_TRUE(cv::Rect2d(panel).contains(e.best_bin)) << e.best_bin;
  EXPECT_GE(e.total_hits, e.max_bin_hits);
  EXPECT_GE(e.max_bin_hits, 10);
}

INSTANTIATE_TEST_SUITE_P(
    SizesPositionsBrightness, WayPointPanelTest,
    ::testing::Combine(::testing::Values(16, 32, 64, 96),
                       ::testing::Values(cv::Point(20, 30), cv::Point(130, 70),
                                         cv::Point(200, 120)),
                       ::testing::Values(0.45, 0.7, 1.0)));

TEST(WayPointTest, ScalesWithResolution) {
  const cv::Rect small(100, 60, 48, 48);
  const cv::Rect large(200, 120, 96, 96);
  const WayPointEstimate a = FindWayPoint(PanelScene(kPanelReference, small, 0.8, 1));
  const WayPointEstimate b = FindWayPoint(PanelScene({640, 480}, large, 0.8, 1));
  ASSERT_TRUE(a.found());
  ASSERT_TRUE(b.found());
  EXPECT_NEAR(b.centroid.x, 2 * a.centroid.x, 2 * Tolerance(small));
  EXPECT_NEAR(b.centroid.y, 2 * a.centroid.y, 2 * Tolerance(small));
  EXPECT_NEAR(b.centroid.x, testing::Centre(large).x, Tolerance(large));
  EXPECT_GT(b.total_hits, 3 * a.total_hits);  // four times the area
}

TEST(WayPointTest, PlainRedOrBlueWallsAreNotTheEndpoint) {
  for (const cv::Vec3b& colour : {testing::kPanelRed, testing::kPanelBlue}) {
    cv::Mat rgb = ArenaBackground(kPanelReference);
    FillRect(rgb, cv::Rect(60, 20, 160, 90), colour);
    testing::AddNoise(rgb, 3.0, 2);
    const WayPointEstimate e = FindWayPoint(rgb);
    EXPECT_FALSE(e.found());
    EXPECT_EQ(e.total_hits, 0);
    EXPECT_EQ(e.centroid, cv::Point2d(-1, -1));
    EXPECT_EQ(e.best_bin, cv::Point2d(-1, -1));
  }
}

TEST(WayPointTest, DistractorsDoNotPullTheEstimate) {
  const cv::Rect panel(40, 40, 48, 48);
  cv::Mat rgb = ArenaBackground(kPanelReference);
  DrawCheckerboard(rgb, panel, 4);
  FillRect(rgb, cv::Rect(200, 10, 100, 60), testing::kPanelRed);
  FillRect(rgb, cv::Rect(200, 150, 100, 60), testing::kPanelBlue);  // 80 px below the red
  testing::AddNoise(rgb, 3.0, 3);
  const WayPointEstimate e = FindWayPoint(rgb);
  ASSERT_TRUE(e.found());
  EXPECT_NEAR(e.centroid.x, testing::Centre(panel).x, Tolerance(panel));
  EXPECT_NEAR(e.centroid.y, testing::Centre(panel).y, Tolerance(panel));
}

// Enough blue within checker_radius_px (6 at 320x240) always makes red a candidate; beyond the
// radius rounded up to the 2 px cell grid (7) never does.
TEST(WayPointTest, NeighbourhoodRadiusContract) {
  for (int gap = 1; gap <= 10; ++gap) {
    cv::Mat rgb = ArenaBackground(kPanelReference);
    FillRect(rgb, cv::Rect(100, 100, 30, 30), testing::kPanelRed);             // x 100..129
    FillRect(rgb, cv::Rect(129 + gap, 100, 30, 30), testing::kPanelBlue);      // distance gap
    const int hits = FindWayPoint(rgb).total_hits;
    if (gap <= 6) {
      EXPECT_GT(hits, 0) << "gap " << gap;
    } else if (gap >= 8) {
      EXPECT_EQ(hits, 0) << "gap " << gap;
    }
  }
}

TEST(WayPointTest, TooSmallAPanelIsNotEnoughButStillLocated) {
  const cv::Rect panel(150, 100, 4, 4);  // 16 pixels < min_total_hits
  cv::Mat rgb = ArenaBackground(kPanelReference);
  DrawCheckerboard(rgb, panel, 2);
  const WayPointEstimate e = FindWayPoint(rgb);
  EXPECT_EQ(e.status, DetectionStatus::kNotEnoughPixels);
  EXPECT_EQ(e.total_hits, 16);
  EXPECT_NEAR(e.centroid.x, 151.5, 1e-9);
  EXPECT_NEAR(e.centroid.y, 101.5, 1e-9);
}

TEST(WayPointTest, BinThresholdDecidesTheStatus) {
  const cv::Rect panel(100, 60, 32, 32);
  const cv::Mat rgb = PanelScene(kPanelReference, panel, 1.0, 4);
  WayPointOptions strict;
  strict.min_bin_hits = 401;  // more than a 20x20 bin can hold
  const WayPointEstimate e = FindWayPoint(rgb, strict);
  EXPECT_EQ(e.status, DetectionStatus::kNotEnoughPixels);
  EXPECT_GT(e.total_hits, 0);
  EXPECT_TRUE(cv::Rect2d(panel).contains(e.best_bin));
}

// Heavy noise turns some grey pixels red or blue; isolated, they never reach the checker support.
TEST(WayPointTest, NoiseAloneFindsNothing) {
  for (double light : {0.45, 0.6, 1.0}) {
    for (double sigma : {10.0, 15.0}) {
      cv::Mat rgb = ArenaBackground(kPanelReference, light);
      testing::AddNoise(rgb, sigma, 9);
      const WayPointEstimate e = FindWayPoint(rgb);
      EXPECT_FALSE(e.found()) << "light " << light << " sigma " << sigma;
      EXPECT_LE(e.total_hits, 5) << "light " << light << " sigma " << sigma;
    }
  }
}

TEST(WayPointTest, FindsThePanelThroughHeavyNoise) {
  const cv::Rect panel(100, 60, 48, 48);
  cv::Mat rgb = ArenaBackground(kPanelReference, 0.6);
  DrawCheckerboard(rgb, panel, 4, 0.6);
  testing::AddNoise(rgb, 15.0, 10);
  const WayPointEstimate e = FindWayPoint(rgb);
  ASSERT_TRUE(e.found());
  EXPECT_NEAR(e.centroid.x, testing::Centre(panel).x, Tolerance(panel));
  EXPECT_NEAR(e.centroid.y, testing::Centre(panel).y, Tolerance(panel));
}

TEST(WayPointTest, AFewPixelsOfTheOtherColourAreNotSupport) {
  // Seven blue pixels next to a red wall: too few (min_checker_support = 8) to make any red pixel
  // a candidate; only the blue pixels themselves, which have plenty of red around, are.
  cv::Mat rgb = ArenaBackground(kPanelReference);
  FillRect(rgb, cv::Rect(100, 100, 30, 30), testing::kPanelRed);
  FillRect(rgb, cv::Rect(131, 110, 1, 7), testing::kPanelBlue);
  EXPECT_EQ(FindWayPoint(rgb).total_hits, 7);
  FillRect(rgb, cv::Rect(131, 117, 1, 1), testing::kPanelBlue);  // the eighth
  EXPECT_GT(FindWayPoint(rgb).total_hits, 8 + 20);               // red pixels now count
}

TEST(WayPointTest, CandidateMaskIsWhatIsCounted) {
  const cv::Rect panel(60, 50, 64, 64);
  const cv::Mat rgb = PanelScene(kPanelReference, panel, 0.9, 6);
  const cv::Mat mask = CheckerboardCandidates(rgb);
  ASSERT_EQ(mask.type(), CV_8UC1);
  ASSERT_EQ(mask.size(), rgb.size());
  EXPECT_EQ(cv::countNonZero(mask), FindWayPoint(rgb).total_hits);
  cv::Mat outside = mask.clone();
  outside(panel).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside), 0);
  // 16 px squares, radius 6-7: square interiors further than that from an edge are not
  // candidates (the centre of the top-left square, 8 px from its edges)...
  EXPECT_EQ(mask.at<uchar>(panel.y + 7, panel.x + 7), 0);
  // ...while pixels next to an inner edge are.
  EXPECT_EQ(mask.at<uchar>(panel.y + 7, panel.x + 15), 255);
}

TEST(WayPointTest, RejectsBadImagesAndOptions) {
  EXPECT_THROW(FindWayPoint(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(FindWayPoint(cv::Mat(10, 10, CV_8UC4)), std::invalid_argument);
  WayPointOptions o;
  o.bin_px = 0;
  try {
    o.Validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("WayPointOptions.bin_px = 0: must be in [1, 1000]"));
  }
  o = WayPointOptions{};
  o.color.min_value = 0;
  try {
    o.Validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("WayPointOptions.color: ColorOptions.min_value = 0"));
  }
}

}  // namespace
}  // namespace overwatch::vision
