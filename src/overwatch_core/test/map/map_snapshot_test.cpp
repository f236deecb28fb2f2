#include "overwatch/core/map/map_snapshot.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "overwatch/core/map/map_legend.hpp"
#include "synthetic_scenes.hpp"

namespace overwatch::map {
namespace {

SharedMapOptions SmallMap() {
  SharedMapOptions o;
  o.sonar = scenes::AtrvJrSonarModel();
  o.grid.resolution_m = 0.1;
  o.grid.origin_x_m = 0;
  o.grid.origin_y_m = 0;
  o.grid.width_cells = 40;
  o.grid.height_cells = 30;
  o.track_spacing_m = 0;
  return o;
}

// Distance in RGB space between a pixel and a colour.
double ColourDistance(const cv::Mat& rgb, cv::Point px, cv::Vec3b colour) {
  const cv::Vec3b p = rgb.at<cv::Vec3b>(px);
  return cv::norm(cv::Vec3d(p[0], p[1], p[2]) - cv::Vec3d(colour[0], colour[1], colour[2]));
}

TEST(DrawCoverSegments, DrawsTheSegmentInCoverColourAndNothingElsewhere) {
  const SharedMap map(SmallMap());  // 4 m x 3 m at 0.1 m, 2 px per cell
  cv::Mat rgb = RenderSnapshot(map);
  CoverSegment s;
  s.a = {1.0, 1.5};
  s.b = {3.0, 1.5};
  s.b_cut = true;
  DrawCoverSegments(rgb, map.grid(), {s}, 2);
  // World (2.0, 1.5) is image column 40, row 30 at 20 px per metre.
  EXPECT_LT(ColourDistance(rgb, {40, 30}, kCoverRgb), 30);
  EXPECT_LT(ColourDistance(rgb, {40, 10}, kUnknownRgb), 1);  // 1 m away: untouched
  const cv::Mat with_key = AddMapLegend(rgb, map.grid(), map.tracks(), 2, "", true);
  const cv::Mat without = AddMapLegend(rgb, map.grid(), map.tracks(), 2, "");
  EXPECT_EQ(with_key.cols, without.cols);
  EXPECT_GE(with_key.rows, without.rows);
}

TEST(RenderSnapshot, EmptyMapIsUnknownColourAtTheRequestedScale) {
  const SharedMap map(SmallMap());
  SnapshotOptions options;
  options.pixels_per_cell = 3;
  const cv::Mat rgb = RenderSnapshot(map, options);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(rgb.rows, 30 * 3);
  EXPECT_EQ(rgb.cols, 40 * 3);
  cv::Mat diff;
  cv::absdiff(rgb, cv::Scalar(kUnknownRgb[0], kUnknownRgb[1], kUnknownRgb[2]), diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST(RenderSnapshot, NorthIsUpAndShadesFollowProbability) {
  OccupancyGrid grid(SmallMap().grid);
  cv::Mat hit = cv::Mat::zeros(30, 40, CV_8UC1), free = cv::Mat::zeros(30, 40, CV_8UC1);
  hit.at<std::uint8_t>(29, 39) = 255;   // north-east corner cell (cx 39, cy 29)
  free.at<std::uint8_t>(0, 0) = 255;    // south-west corner cell
  for (int k = 0; k < 10; ++k) grid.Update(grid.bounds(), free, hit);
  SnapshotOptions options;
  options.pixels_per_cell = 2;
  const cv::Mat rgb = RenderSnapshot(grid, {}, options);
  const cv::Vec3b north_east = rgb.at<cv::Vec3b>(0, 79);  // top-right pixel
  const cv::Vec3b south_west = rgb.at<cv::Vec3b>(59, 0);  // bottom-left pixel
  EXPECT_EQ(north_east, cv::Vec3b(0, 0, 0));        // at the max clamp: black
  EXPECT_EQ(south_west, cv::Vec3b(255, 255, 255));  // at the min clamp: white
  EXPECT_EQ(rgb.at<cv::Vec3b>(59, 79), kUnknownRgb);  // south-east: never observed
  EXPECT_EQ(rgb.at<cv::Vec3b>(0, 0), kUnknownRgb);    // north-west: never observed
}

TEST(RenderSnapshot, RobotsGetDistinctColouredTracks) {
  SharedMap map(SmallMap());
  for (int k = 0; k <= 10; ++k) {
    map.Add(PositionReport{"r4", PositionSource::kOdometry, k, Pose2D{0.5 + 0.2 * k, 1.05, 0}});
    map.Add(PositionReport{"r5", PositionSource::kOdometry, k, Pose2D{0.5 + 0.2 * k, 2.05, 0}});
  }
  SnapshotOptions options;
  options.pixels_per_cell = 4;
  options.track_thickness_px = 3;
  options.draw_robots = false;
  const cv::Mat rgb = RenderSnapshot(map, options);
  // Image row of world y: (height - y / res) * ppc - 0.5.
  const cv::Point on_r4(60, static_cast<int>((30 - 10.5) * 4 - 0.5));
  const cv::Point on_r5(60, static_cast<int>((30 - 20.5) * 4 - 0.5));
  EXPECT_LT(ColourDistance(rgb, on_r4, TrackColour(0)), 40);
  EXPECT_LT(ColourDistance(rgb, on_r5, TrackColour(1)), 40);
  EXPECT_GT(cv::norm(cv::Vec3d(TrackColour(0)) - cv::Vec3d(TrackColour(1))), 100);
  EXPECT_EQ(rgb.at<cv::Vec3b>(100, 60), kUnknownRgb);
}

TEST(RenderSnapshot, DrawsTheRobotAtItsPose) {
  SharedMap map(SmallMap());
  map.Add(PositionReport{"r4", PositionSource::kOdometry, 0, Pose2D{2.0, 1.5, 0}});
  SnapshotOptions with, without;
  without.draw_robots = false;
  const cv::Mat a = RenderSnapshot(map, with), b = RenderSnapshot(map, without);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 20);
}

TEST(WriteSnapshotPng, WritesALosslessPngThatReadsBack) {
  SharedMap map(SmallMap());
  map.Add(PositionReport{"r4", PositionSource::kOdometry, 0, Pose2D{2.0, 1.5, 0.5}});
  const cv::Mat rgb = RenderSnapshot(map);
  const std::string path = ::testing::TempDir() + "overwatch_map_snapshot_test.png";
  WriteSnapshotPng(path, rgb);
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  std::remove(path.c_str());
  ASSERT_FALSE(bgr.empty());
  cv::Mat back, diff;
  cv::cvtColor(bgr, back, cv::COLOR_BGR2RGB);
  cv::absdiff(back, rgb, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST(WriteSnapshotPng, FailuresNameThePath) {
  const cv::Mat rgb(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([&] { WriteSnapshotPng("/nonexistent-dir/map.png", rgb); },
              ThrowsMessage<SnapshotWriteError>(HasSubstr("/nonexistent-dir/map.png")));
  EXPECT_THAT([&] { WriteSnapshotPng(::testing::TempDir() + "map.jpg", rgb); },
              ThrowsMessage<SnapshotWriteError>(HasSubstr(".png")));
  EXPECT_THAT([&] { WriteSnapshotPng(::testing::TempDir() + "map.png", cv::Mat()); },
              ThrowsMessage<SnapshotWriteError>(HasSubstr("RGB")));
}

TEST(SnapshotOptions, RejectsBadValuesNamingTheField) {
  SnapshotOptions o;
  o.pixels_per_cell = 0;
  EXPECT_THAT([&] { o.Validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                         ::testing::HasSubstr("pixels_per_cell")));
  o = {};
  o.track_thickness_px = 17;
  EXPECT_THAT([&] { o.Validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                         ::testing::HasSubstr("track_thickness_px")));
}

// The key panel next to the snapshot (map_legend.hpp).

SharedMap TwoRobots() {
  SharedMap map(SmallMap());
  map.Add(PositionReport{"r4", PositionSource::kOdometry, 0, Pose2D{1.0, 1.0, 0}});
  map.Add(PositionReport{"r5", PositionSource::kOdometry, 0, Pose2D{2.0, 2.0, 0}});
  return map;
}

// Pixels of the image region that are exactly this colour.
int CountColour(const cv::Mat& rgb, cv::Vec3b colour) {
  int n = 0;
  for (int r = 0; r < rgb.rows; ++r) {
    for (int c = 0; c < rgb.cols; ++c) n += rgb.at<cv::Vec3b>(r, c) == colour;
  }
  return n;
}

TEST(AddMapLegend, KeepsTheMapAndAddsAPanelWithEachRobotsColour) {
  const SharedMap map = TwoRobots();
  const cv::Mat rgb = RenderSnapshot(map);
  const cv::Mat out = AddMapLegend(rgb, map.grid(), map.tracks(), 2, "sim 1.0 s");
  ASSERT_EQ(out.type(), CV_8UC3);
  EXPECT_GT(out.cols, rgb.cols);
  EXPECT_GE(out.rows, rgb.rows);
  cv::Mat diff;
  cv::absdiff(out(cv::Rect(0, 0, rgb.cols, rgb.rows)), rgb, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);  // the map itself is untouched
  const cv::Mat panel = out(cv::Rect(rgb.cols, 0, out.cols - rgb.cols, out.rows));
  EXPECT_GT(CountColour(panel, TrackColour(0)), 50);  // a solid swatch per robot
  EXPECT_GT(CountColour(panel, TrackColour(1)), 50);
  EXPECT_GT(CountColour(panel, kUnknownRgb), 50);
}

TEST(AddMapLegend, ScaleBarIsOneMetreAtTheMapsScale) {
  const SharedMap map = TwoRobots();
  const cv::Mat rgb = RenderSnapshot(map);
  const cv::Mat small = AddMapLegend(rgb, map.grid(), map.tracks(), 2, "");
  const cv::Mat large = AddMapLegend(rgb, map.grid(), map.tracks(), 6, "");
  // Darker ink in the panel: the 6 ppc bar (60 px) has more of it than the 2 ppc bar (20 px).
  const auto ink = [&](const cv::Mat& img) {
    cv::Mat grey;
    cv::cvtColor(img(cv::Rect(rgb.cols, 0, img.cols - rgb.cols, img.rows)), grey, cv::COLOR_RGB2GRAY);
    return cv::countNonZero(grey < 100);
  };
  EXPECT_GT(ink(large), ink(small) + 60);
}

TEST(AddMapLegend, RejectsANonRgbImage) {
  const SharedMap map = TwoRobots();
  const cv::Mat grey(10, 10, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(AddMapLegend(grey, map.grid(), map.tracks(), 2, ""), std::invalid_argument);
  EXPECT_THROW(AddMapLegend(RenderSnapshot(map), map.grid(), map.tracks(), 0, ""),
               std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::map
