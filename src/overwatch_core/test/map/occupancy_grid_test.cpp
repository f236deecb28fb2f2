#include "overwatch/core/map/occupancy_grid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace overwatch::map {
namespace {

GridOptions Small() {
  GridOptions o;
  o.resolution_m = 0.1;
  o.origin_x_m = -1.0;
  o.origin_y_m = 2.0;
  o.width_cells = 10;
  o.height_cells = 20;
  return o;
}

cv::Mat Mask(cv::Size size, cv::Point set = {-1, -1}) {
  cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
  if (set.x >= 0) m.at<std::uint8_t>(set) = 255;
  return m;
}

std::string ValidationMessage(const GridOptions& o) {
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OccupancyGrid, CellOfFollowsOriginAndResolution) {
  const OccupancyGrid grid(Small());
  EXPECT_EQ(grid.CellOf({-1.0, 2.0}), cv::Point(0, 0));
  EXPECT_EQ(grid.CellOf({-0.95, 2.35}), cv::Point(0, 3));
  EXPECT_EQ(grid.CellOf({-0.01, 3.99}), cv::Point(9, 19));
  EXPECT_FALSE(grid.CellOf({0.0, 2.5}).has_value());     // x = origin + width * res: outside
  EXPECT_FALSE(grid.CellOf({-1.0001, 2.5}).has_value());
  EXPECT_FALSE(grid.CellOf({-0.5, 4.0}).has_value());
  EXPECT_FALSE(grid.CellOf({std::nan(""), 2.5}).has_value());
}

TEST(OccupancyGrid, CentreOfIsInsideItsCell) {
  const OccupancyGrid grid(Small());
  for (int cx = 0; cx < grid.width(); ++cx) {
    for (int cy = 0; cy < grid.height(); ++cy) {
      EXPECT_EQ(grid.CellOf(grid.CentreOf({cx, cy})), cv::Point(cx, cy));
      const cv::Point2d g = grid.ToGridCoords(grid.CentreOf({cx, cy}));
      EXPECT_NEAR(g.x, cx, 1e-9);
      EXPECT_NEAR(g.y, cy, 1e-9);
    }
  }
}

TEST(OccupancyGrid, StartsUnknownEverywhere) {
  const OccupancyGrid grid(Small());
  const std::vector<std::int8_t> data = grid.ToOccupancyData();
  ASSERT_EQ(data.size(), 200u);
  for (std::int8_t v : data) EXPECT_EQ(v, -1);
  EXPECT_FALSE(grid.IsKnown({4, 4}));
  EXPECT_DOUBLE_EQ(grid.Probability({4, 4}), 0.5);
}

TEST(OccupancyGrid, DataIsRowMajorFromTheOriginCell) {
  OccupancyGrid grid(Small());
  grid.Update(grid.bounds(), Mask({10, 20}), Mask({10, 20}, {3, 7}));
  const std::vector<std::int8_t> data = grid.ToOccupancyData();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (i == 3 + 7 * 10) {
      EXPECT_EQ(data[i], static_cast<std::int8_t>(std::lround(100 / (1 + std::exp(-0.85)))));
    } else {
      EXPECT_EQ(data[i], -1) << i;
    }
  }
}

TEST(OccupancyGrid, UpdateWorksInsideItsRoi) {
  OccupancyGrid grid(Small());
  const cv::Rect roi(2, 5, 3, 4);
  grid.Update(roi, Mask(roi.size(), {1, 2}), Mask(roi.size()));
  EXPECT_TRUE(grid.IsKnown({3, 7}));
  EXPECT_NEAR(grid.LogOdds({3, 7}), -0.4, 1e-6);
  EXPECT_LT(grid.ToOccupancyData()[3 + 7 * 10], 50);
  EXPECT_FALSE(grid.IsKnown({1, 2}));
}

TEST(OccupancyGrid, HitWinsOverFreeInOneUpdate) {
  OccupancyGrid grid(Small());
  grid.Update(grid.bounds(), Mask({10, 20}, {5, 5}), Mask({10, 20}, {5, 5}));
  EXPECT_NEAR(grid.LogOdds({5, 5}), 0.85, 1e-6);
}

TEST(OccupancyGrid, LogOddsAreClamped) {
  OccupancyGrid grid(Small());
  cv::Mat one = Mask({10, 20}, {1, 1});
  cv::Mat other = Mask({10, 20}, {2, 2});
  for (int k = 0; k < 100; ++k) grid.Update(grid.bounds(), other, one);
  EXPECT_NEAR(grid.LogOdds({1, 1}), 3.5, 1e-6);
  EXPECT_NEAR(grid.LogOdds({2, 2}), -2.0, 1e-6);
  const std::vector<std::int8_t> data = grid.ToOccupancyData();
  EXPECT_EQ(data[1 + 1 * 10], 97);  // round(100 / (1 + e^-3.5))
  EXPECT_EQ(data[2 + 2 * 10], 12);  // round(100 / (1 + e^2))
  // Once clamped, one contrary observation moves it straight away.
  grid.Update(grid.bounds(), one, Mask({10, 20}));
  EXPECT_NEAR(grid.LogOdds({1, 1}), 3.1, 1e-6);
}

TEST(GridOptions, DefaultsAreValid) { EXPECT_NO_THROW(GridOptions{}.Validate()); }

TEST(GridOptions, RejectsBadValuesNamingTheField) {
  using ::testing::HasSubstr;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GridOptions o;
  o.resolution_m = 0;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("resolution_m"));
  o = {};
  o.resolution_m = nan;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("resolution_m"));
  o = {};
  o.origin_y_m = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ValidationMessage(o), HasSubstr("origin_y_m"));
  o = {};
  o.width_cells = 0;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("width_cells"));
  o = {};
  o.height_cells = 20001;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("height_cells"));
  o = {};
  o.width_cells = 20000;
  o.height_cells = 20000;  // 400 M cells
  EXPECT_THAT(ValidationMessage(o), HasSubstr("width_cells * height_cells"));
  o = {};
  o.hit_log_odds = -0.1;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("hit_log_odds"));
  o = {};
  o.miss_log_odds = 0.1;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("miss_log_odds"));
  o = {};
  o.min_log_odds = 0;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("min_log_odds"));
  o = {};
  o.max_log_odds = -1;
  EXPECT_THAT(ValidationMessage(o), HasSubstr("max_log_odds"));
  o.max_log_odds = -1;
  EXPECT_THROW(OccupancyGrid{o}, std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::map
