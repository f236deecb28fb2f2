#include "overwatch/core/vision/perception.hpp"

#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

using ::testing::HasSubstr;

cv::Mat Frame(cv::Size size, int intruder_x, std::uint64_t seed) {
  const double s = size.width / 320.0;
  const auto r = [s](int x, int y, int w, int h) {
    return cv::Rect(static_cast<int>(x * s), static_cast<int>(y * s), static_cast<int>(w * s),
                    static_cast<int>(h * s));
  };
  cv::Mat rgb = testing::ArenaBackground(size, 0.8);
  testing::DrawCheckerboard(rgb, r(120, 40, 48, 48), 4, 0.8);
  testing::FillRect(rgb, r(200, 60, 60, 110), testing::Shade(testing::kCoverYellow, 0.8));
  testing::FillRect(rgb, r(intruder_x, 100, 20, 50), testing::kIntruderGreen);
  testing::AddNoise(rgb, 3.0, seed);
  return rgb;
}

void ExpectSameWayPoint(const WayPointEstimate& a, const WayPointEstimate& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.total_hits, b.total_hits);
  EXPECT_EQ(a.max_bin_hits, b.max_bin_hits);
  EXPECT_EQ(a.centroid, b.centroid);
  EXPECT_EQ(a.best_bin, b.best_bin);
}

TEST(PerceptionTest, AnalyzerEqualsTheSeparateFunctions) {
  PerceptionOptions options;
  options.wall.color.min_saturation = 70;  // yellow and red/blue rules may differ
  FrameAnalyzer analyzer(options);
  for (const cv::Size size : {cv::Size(320, 240), cv::Size(640, 480), cv::Size(333, 251)}) {
    const cv::Mat previous = Frame(size, 40, 1);
    const cv::Mat current = Frame(size, 52, 2);
    const FrameAnalysis a = analyzer.Analyze(current, previous);
    ExpectSameWayPoint(a.waypoint, FindWayPoint(current, options.waypoint));
    EXPECT_TRUE(a.waypoint.found());
    const WallCells cells = CountWallCells(current, options.wall);
    EXPECT_EQ(cv::countNonZero(a.wall_cells.yellow_count != cells.yellow_count), 0);
    EXPECT_EQ(a.wall_cells.percent_yellow, cells.percent_yellow);
    const WallSearch search{static_cast<int>(a.waypoint.centroid.x), -1, a.waypoint.centroid.x};
    EXPECT_EQ(FindNearestWall(a.wall_cells, search).wall_x,
              FindNearestWall(current, search, options.wall).wall_x);
    EXPECT_TRUE(FindNearestWall(a.wall_cells, search).found());
    ASSERT_TRUE(a.movement.has_value());
    const MovementEstimate m = LookForMovement(previous, current, options.movement);
    EXPECT_EQ(a.movement->moving_pixels, m.moving_pixels);
    EXPECT_EQ(a.movement->average_diff, m.average_diff);
    EXPECT_EQ(a.movement->max_bin_average_diff, m.max_bin_average_diff);
    EXPECT_EQ(a.movement->centroid, m.centroid);
    EXPECT_TRUE(a.movement->detected);
  }
}

TEST(PerceptionTest, NoMovementWithoutAComparablePreviousFrame) {
  FrameAnalyzer analyzer;
  const cv::Mat current = Frame({320, 240}, 40, 3);
  EXPECT_FALSE(analyzer.Analyze(current).movement.has_value());
  EXPECT_FALSE(analyzer.Analyze(current, Frame({640, 480}, 40, 4)).movement.has_value());
  EXPECT_FALSE(analyzer.Analyze(current, cv::Mat(240, 320, CV_8UC1)).movement.has_value());
  EXPECT_TRUE(analyzer.Analyze(current, current).movement.has_value());
  EXPECT_FALSE(analyzer.Analyze(current, current).movement->detected);
}

TEST(PerceptionTest, OptionsAreValidatedWithTheirPath) {
  PerceptionOptions options;
  options.wall.cell_width_px = 0;
  try {
    FrameAnalyzer analyzer(options);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("PerceptionOptions.wall: WallOptions.cell_width_px = 0"));
  }
  FrameAnalyzer analyzer;
  EXPECT_THROW(analyzer.Analyze(cv::Mat()), std::invalid_argument);
}

TEST(PerceptionTest, AnalyzerIsMovable) {
  FrameAnalyzer a;
  FrameAnalyzer b(std::move(a));
  const cv::Mat current = Frame({320, 240}, 40, 5);
  EXPECT_TRUE(b.Analyze(current).waypoint.found());
}

}  // namespace
}  // namespace overwatch::vision
