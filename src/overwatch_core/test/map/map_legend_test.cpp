#include "overwatch/core/map/map_legend.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "overwatch/core/map/map_snapshot.hpp"

namespace overwatch::map {
namespace {

SharedMap TwoRobots() {
  SharedMapOptions o;
  o.grid.resolution_m = 0.1;
  o.grid.origin_x_m = 0;
  o.grid.origin_y_m = 0;
  o.grid.width_cells = 40;
  o.grid.height_cells = 30;
  o.track_spacing_m = 0;
  SharedMap map(o);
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
