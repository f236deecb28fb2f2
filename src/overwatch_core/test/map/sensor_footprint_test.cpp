#include "overwatch/core/map/sensor_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_scenes.hpp"

namespace overwatch::map {
namespace {

using scenes::Ahead;
using scenes::WallAhead;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kWallM = 2.02;  // ahead of the body origin; mid-cell with the default grid

// The grid's nav_msgs data, read by world point: round(100 p), -1 unknown, -2 outside the grid.
class OccupancyView {
 public:
  explicit OccupancyView(const OccupancyGrid& grid) : grid_(grid), data_(grid.ToOccupancyData()) {}

  int At(const Eigen::Vector2d& p) const {
    const auto cell = grid_.CellOf(p);
    if (!cell) return -2;
    return data_[static_cast<std::size_t>(cell->x + cell->y * grid_.width())];
  }
  // Over the 3x3 cells around a point: the largest value (-1 if all unknown) and the smallest
  // known value (101 if none is known). Rasterised lines and arcs may pass a point's neighbour
  // rather than its own cell.
  int MaxAround(const Eigen::Vector2d& p) const {
    int best = -1;
    for (const Eigen::Vector2d& q : Around(p)) best = std::max(best, At(q));
    return best;
  }
  int MinKnownAround(const Eigen::Vector2d& p) const {
    int best = 101;
    for (const Eigen::Vector2d& q : Around(p)) {
      if (At(q) >= 0) best = std::min(best, At(q));
    }
    return best;
  }

 private:
  std::vector<Eigen::Vector2d> Around(const Eigen::Vector2d& p) const {
    const double res = grid_.options().resolution_m;
    std::vector<Eigen::Vector2d> points;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) points.push_back(p + res * Eigen::Vector2d(dx, dy));
    }
    return points;
  }
  const OccupancyGrid& grid_;
  std::vector<std::int8_t> data_;
};

void Fuse(OccupancyGrid& grid, const Footprint& f, int times = 1) {
  for (int k = 0; k < times; ++k) grid.Update(f.roi, f.free, f.hit);
}

class FacingAWall : public ::testing::TestWithParam<double> {
 protected:
  Pose2D robot_{1.01, -2.03, GetParam()};
  OccupancyGrid grid_{GridOptions{}};
};

TEST_P(FacingAWall, SonarRingMarksTheWallOccupiedAndTheSpaceBeforeItFree) {
  const robot::SonarRing ring = scenes::SonarRingFacing(robot_, WallAhead(robot_, kWallM));
  ASSERT_NEAR(ring[8], kWallM - 0.40, 1e-9);  // the centre front sonar sees the wall head-on
  Fuse(grid_, SonarRingFootprint(grid_, robot_, ring, scenes::AtrvJrSonarModel()), 3);
  const OccupancyView view(grid_);
  for (double lateral : {-0.1, 0.0, 0.1}) {
    EXPECT_GT(view.MaxAround(Ahead(robot_, kWallM, lateral)), 50) << "lateral " << lateral;
  }
  for (double d : {0.6, 1.0, 1.4, 1.8}) {
    const int v = view.At(Ahead(robot_, d));
    EXPECT_GE(v, 0) << d;
    EXPECT_LT(v, 50) << d;
  }
  EXPECT_EQ(view.At(Ahead(robot_, kWallM + 0.5)), -1);  // behind the wall: unseen
  EXPECT_EQ(view.At(Ahead(robot_, kWallM + 3.0)), -1);
}

TEST_P(FacingAWall, LadarScanMarksTheWallOccupiedAndTheSpaceBeforeItFree) {
  const robot::LadarScan scan = scenes::LadarScanFacing(robot_, WallAhead(robot_, kWallM));
  Fuse(grid_, LadarScanFootprint(grid_, robot_, scan), 2);
  const OccupancyView view(grid_);
  int wall_cells = 0;
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    if (!std::isfinite(scan.ranges_m[k])) continue;
    const double heading = robot_.yaw_rad + scan.angle_min_rad + k * scan.angle_increment_rad;
    const Eigen::Vector2d direction(std::cos(heading), std::sin(heading));
    const Eigen::Vector2d end = robot_.position() + scan.ranges_m[k] * direction;
    if (!grid_.CellOf(end)) continue;
    EXPECT_GT(view.At(end), 50) << "ray " << k;
    ++wall_cells;
  }
  EXPECT_GT(wall_cells, 100);
  for (double d : {0.3, 1.0, 1.5, 1.9}) {
    EXPECT_LT(view.MinKnownAround(Ahead(robot_, d)), 50) << d;
  }
  EXPECT_EQ(view.At(Ahead(robot_, kWallM + 0.3)), -1);
  // Rays parallel to the wall have no return: free out to range_max, nothing beyond.
  EXPECT_LT(view.MinKnownAround(Ahead(robot_, 0, 7.5)), 50);
  EXPECT_LT(view.MinKnownAround(Ahead(robot_, 0, -7.5)), 50);
  EXPECT_EQ(view.MaxAround(Ahead(robot_, 0, 8.3)), -1);
}

INSTANTIATE_TEST_SUITE_P(Headings, FacingAWall,
                         ::testing::Values(0.0, M_PI / 2, M_PI, -M_PI / 2, 0.3, -2.5));

TEST(SonarRingFootprint, NoEchoClearsTheConeToMaxRange) {
  OccupancyGrid grid{GridOptions{}};
  const Pose2D robot{0, 0, 0};
  robot::SonarRing ring;
  ring.fill(kInf);
  const Footprint f = SonarRingFootprint(grid, robot, ring, scenes::AtrvJrSonarModel());
  EXPECT_EQ(cv::countNonZero(f.hit), 0);
  Fuse(grid, f);
  const OccupancyView view(grid);
  EXPECT_LT(view.At(Ahead(robot, 5.2)), 50);   // 0.4 m mount + 5 m range, minus a bit
  EXPECT_EQ(view.At(Ahead(robot, 5.6)), -1);
  EXPECT_LT(view.At(Ahead(robot, -4.0)), 50);  // rear sonars
}

TEST(SonarRingFootprint, ReadingsThatSayNothingLeaveTheGridUnknown) {
  const OccupancyGrid grid{GridOptions{}};
  robot::SonarRing ring;
  ring.fill(std::numeric_limits<double>::quiet_NaN());
  ring[0] = -1.0;
  ring[1] = 0.0;
  ring[2] = 0.05;  // below the 0.15 m minimum
  const Footprint f = SonarRingFootprint(grid, Pose2D{}, ring, scenes::AtrvJrSonarModel());
  EXPECT_EQ(cv::countNonZero(f.free), 0);
  EXPECT_EQ(cv::countNonZero(f.hit), 0);
}

TEST(SonarRingFootprint, OneEchoHitsAnArcAtItsRange) {
  const OccupancyGrid grid{GridOptions{}};
  robot::SonarRing ring;
  ring.fill(std::numeric_limits<double>::quiet_NaN());
  ring[8] = 1.0;  // front centre, mounted at (0.4, 0) facing +x
  const Footprint f = SonarRingFootprint(grid, Pose2D{}, ring, scenes::AtrvJrSonarModel());
  const cv::Point2d apex = grid.ToGridCoords({0.4, 0.0}) - cv::Point2d(f.roi.tl());
  std::vector<cv::Point> hits;
  cv::findNonZero(f.hit, hits);
  ASSERT_FALSE(hits.empty());
  for (const cv::Point& h : hits) {
    const double range_cells = std::hypot(h.x - apex.x, h.y - apex.y);
    const double bearing = std::atan2(h.y - apex.y, h.x - apex.x);
    EXPECT_NEAR(range_cells, 20.0, 1.5);  // 1 m at 0.05 m
    EXPECT_LE(std::abs(bearing), scenes::AtrvJrSonar().beam_width_rad / 2 + 0.06);
  }
  // The arc spans the cone: 25 degrees of a 20-cell radius is about 9 cells.
  EXPECT_GE(hits.size(), 8u);
}

TEST(SonarRingFootprint, RobotOffTheGridTouchesNothing) {
  const OccupancyGrid grid{GridOptions{}};
  robot::SonarRing ring;
  ring.fill(1.0);
  EXPECT_TRUE(SonarRingFootprint(grid, Pose2D{100, 100, 0}, ring, scenes::AtrvJrSonarModel()).empty());
  EXPECT_TRUE(SonarRingFootprint(grid, Pose2D{1e15, -1e15, 0}, ring, scenes::AtrvJrSonarModel()).empty());
}

TEST(LadarScanFootprint, ValidScanChecksRangeAndAngles) {
  robot::LadarScan scan;
  scan.angle_increment_rad = 0.01;
  scan.range_max_m = 8;
  EXPECT_TRUE(ValidScan(scan));
  scan.range_max_m = 0;
  EXPECT_FALSE(ValidScan(scan));
  scan.range_max_m = kInf;
  EXPECT_FALSE(ValidScan(scan));
  scan.range_max_m = 8;
  scan.angle_min_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ValidScan(scan));
}

TEST(LadarScanFootprint, NaNAndNonPositiveRangesSayNothing) {
  const OccupancyGrid grid{GridOptions{}};
  robot::LadarScan scan;
  scan.angle_increment_rad = 0.1;
  scan.range_max_m = 8;
  scan.ranges_m = {std::numeric_limits<float>::quiet_NaN(), -1.0f, 0.0f};
  const Footprint f = LadarScanFootprint(grid, Pose2D{}, scan);
  EXPECT_EQ(cv::countNonZero(f.free), 0);
  EXPECT_EQ(cv::countNonZero(f.hit), 0);
}

TEST(SonarModel, RejectsBadValuesNamingTheField) {
  SonarModel model = scenes::AtrvJrSonarModel();
  model.layout.beam_width_rad = 0;
  EXPECT_THAT([&] { model.Validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("beam_width_rad")));
  model = scenes::AtrvJrSonarModel();
  model.ranges.min_valid_m = -1;
  EXPECT_THAT([&] { model.Validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("min_valid_m")));
}

}  // namespace
}  // namespace overwatch::map
