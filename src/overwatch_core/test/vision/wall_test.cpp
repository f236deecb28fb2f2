#include "overwatch/core/vision/wall.hpp"

#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

using testing::ArenaBackground;
using testing::FillRect;
using ::testing::HasSubstr;

const cv::Size kWallReference(320, 240);

cv::Mat WallScene(cv::Size size, std::initializer_list<cv::Rect> walls, double light = 1.0) {
  cv::Mat rgb = ArenaBackground(size, light);
  for (const cv::Rect& w : walls) FillRect(rgb, w, testing::Shade(testing::kCoverYellow, light));
  return rgb;
}

TEST(WallTest, NearestWallRightOfTheEndpoint) {
  // x 150..199 = cell columns 30..39; y 60..159 = 20 rows of cell row 1, all of rows 2 and 3.
  const cv::Mat rgb = WallScene(kWallReference, {cv::Rect(150, 60, 50, 100)});
  const WallEstimate e = FindNearestWall(rgb, {100, -1, 100.0});
  ASSERT_TRUE(e.found());
  EXPECT_EQ(e.wall_x, 150);  // the cell's edge nearer the endpoint
  EXPECT_EQ(e.wall_point, cv::Point(152, 140));  // column 30, its fullest (lowest) cell
  EXPECT_EQ(e.wall_cells, 30);
  EXPECT_NEAR(e.percent_yellow, 100.0 * 50 * 100 / (320 * 240), 1e-9);
}

TEST(WallTest, NearestWallLeftOfTheEndpoint) {
  const cv::Mat rgb = WallScene(kWallReference, {cv::Rect(40, 80, 50, 80)});
  const WallEstimate e = FindNearestWall(rgb, {0, 200, 200.0});
  ASSERT_TRUE(e.found());
  EXPECT_EQ(e.wall_x, 89);  // right edge of the cell column 85..89
  EXPECT_EQ(e.wall_point.x, 87);
}

TEST(WallTest, WallsWithAGapAreSeparateCandidates) {
  const cv::Mat rgb =
      WallScene(kWallReference, {cv::Rect(150, 60, 30, 120), cv::Rect(220, 60, 40, 120)});
  EXPECT_EQ(FindNearestWall(rgb, {100, 319, 100.0}).wall_x, 150);
  // The region starts past the first wall: the second is found.
  EXPECT_EQ(FindNearestWall(rgb, {185, 319, 100.0}).wall_x, 220);
  // From the right: the second wall's right edge, and the bounds may come in either order.
  EXPECT_EQ(FindNearestWall(rgb, {300, 0, 300.0}).wall_x, 259);
  // Nothing yellow in the gap itself.
  const WallEstimate gap = FindNearestWall(rgb, {182, 217, 200.0});
  EXPECT_FALSE(gap.found());
  EXPECT_EQ(gap.wall_cells, 0);
  EXPECT_EQ(gap.wall_x, -1);
}

TEST(WallTest, ACellIsWallWithMoreThanFortyYellowPixels) {
  // One 5x40 cell: columns 100..104, rows 80..119.
  cv::Mat rgb = WallScene(kWallReference, {cv::Rect(100, 80, 5, 8)});  // exactly 40
  EXPECT_FALSE(FindNearestWall(rgb, {0, -1, 0.0}).found());
  FillRect(rgb, cv::Rect(100, 88, 1, 1), testing::kCoverYellow);   // 41
  const WallEstimate e = FindNearestWall(rgb, {0, -1, 0.0});
  ASSERT_TRUE(e.found());
  EXPECT_EQ(e.wall_cells, 1);
  EXPECT_EQ(e.wall_x, 100);
}

TEST(WallTest, ANarrowerEdgeCellNeedsTheSameFraction) {
  // 323 px wide (cells still 5x40): the last cell column is 320..322, 3 px wide, so 120 px.
  // Wall when count * 200 > 40 * 120, i.e. more than 24 yellow pixels.
  cv::Mat rgb = WallScene({323, 240}, {cv::Rect(320, 80, 3, 8)});  // 24
  const WallCells cells = CountWallCells(rgb);
  ASSERT_EQ(cells.cell_px, cv::Size(5, 40));
  ASSERT_EQ(cells.yellow_count.cols, 65);
  EXPECT_EQ(cells.CellRect(2, 64), cv::Rect(320, 80, 3, 40));
  EXPECT_FALSE(cells.IsWall(2, 64));
  FillRect(rgb, cv::Rect(320, 88, 1, 1), testing::kCoverYellow);  // 25
  EXPECT_TRUE(CountWallCells(rgb).IsWall(2, 64));
}

TEST(WallTest, CellsAndThresholdScaleWithResolution) {
  const cv::Mat small = WallScene(kWallReference, {cv::Rect(150, 60, 50, 100)});
  const cv::Mat large = WallScene({640, 480}, {cv::Rect(300, 120, 100, 200)});
  const WallCells cells = CountWallCells(large);
  EXPECT_EQ(cells.cell_px, cv::Size(10, 80));
  EXPECT_EQ(cells.yellow_count.size(), cv::Size(64, 6));
  const WallEstimate a = FindNearestWall(small, {100, -1, 100.0});
  const WallEstimate b = FindNearestWall(large, {200, -1, 200.0});
  ASSERT_TRUE(b.found());
  EXPECT_EQ(b.wall_x, 2 * a.wall_x);
  EXPECT_EQ(b.wall_cells, a.wall_cells);
  EXPECT_NEAR(b.percent_yellow, a.percent_yellow, 1e-9);
  // 10x80 cells: 160 yellow pixels are not a wall, 161 are.
  cv::Mat edge = WallScene({640, 480}, {cv::Rect(0, 0, 10, 16)});
  EXPECT_FALSE(CountWallCells(edge).IsWall(0, 0));
  FillRect(edge, cv::Rect(0, 16, 1, 1), testing::kCoverYellow);
  EXPECT_TRUE(CountWallCells(edge).IsWall(0, 0));
}

TEST(WallTest, DimNoisyLightStillFindsTheWall) {
  cv::Mat rgb = WallScene(kWallReference, {cv::Rect(150, 60, 50, 100)}, 0.45);
  testing::AddNoise(rgb, 3.0, 21);
  const WallEstimate e = FindNearestWall(rgb, {100, -1, 100.0});
  ASSERT_TRUE(e.found());
  EXPECT_EQ(e.wall_x, 150);
  EXPECT_NEAR(e.percent_yellow, 100.0 * 50 * 100 / (320 * 240), 0.05);
}

TEST(WallTest, NoYellowIsNotEnoughPixels) {
  const WallEstimate e = FindNearestWall(ArenaBackground(kWallReference), {0, -1, 160.0});
  EXPECT_EQ(e.status, DetectionStatus::kNotEnoughPixels);
  EXPECT_EQ(e.wall_cells, 0);
  EXPECT_EQ(e.wall_point, cv::Point(-1, -1));
  EXPECT_EQ(e.percent_yellow, 0.0);
}

TEST(WallTest, RejectsBadImagesAndOptions) {
  EXPECT_THROW(FindNearestWall(cv::Mat(), {0, -1, 0.0}), std::invalid_argument);
  WallOptions o;
  o.min_yellow_per_cell = 200;
  try {
    o.Validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("WallOptions.min_yellow_per_cell = 200: must be in [0, 199]"));
  }
  o = WallOptions{};
  o.cell_width_px = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::vision
