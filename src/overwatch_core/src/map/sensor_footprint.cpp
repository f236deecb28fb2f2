#include "overwatch/core/map/sensor_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "overwatch/core/geometry/transform.hpp"
#include "overwatch/util/option_error.hpp"
#include "overwatch/util/require.hpp"

namespace overwatch::map {
namespace {

constexpr int kShift = 4;  // fixed-point bits for OpenCV drawing: 1/16 cell
constexpr double kFixedOne = 1 << kShift;
constexpr double kRadToDeg = 180.0 / M_PI;

cv::Point ToFixed(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kFixedOne)),
          static_cast<int>(std::lround(p.y * kFixedOne))};
}

// A grid coordinate as an int, clamped just outside the grid (so far-away values cannot overflow).
int ClampToGrid(double coordinate, int size) {
  return static_cast<int>(std::clamp(coordinate, -1.0, size + 1.0));
}

// The grid cells within reach_m of centre_m, clipped to the grid, with zeroed masks.
Footprint EmptyFootprint(const OccupancyGrid& grid, const Eigen::Vector2d& centre_m,
                         double reach_m) {
  const cv::Point2d c = grid.ToGridCoords(centre_m);
  const double r = reach_m / grid.options().resolution_m + 2;
  const cv::Point low(ClampToGrid(std::floor(c.x - r), grid.width()),
                      ClampToGrid(std::floor(c.y - r), grid.height()));
  const cv::Point high(ClampToGrid(std::ceil(c.x + r) + 1, grid.width()),
                       ClampToGrid(std::ceil(c.y + r) + 1, grid.height()));
  Footprint f;
  f.roi = cv::Rect(low, high) & grid.bounds();
  f.free = cv::Mat::zeros(f.roi.size(), CV_8UC1);
  f.hit = cv::Mat::zeros(f.roi.size(), CV_8UC1);
  return f;
}

// Grid coordinates of a world point relative to the footprint's roi.
cv::Point2d InRoi(const OccupancyGrid& grid, const Footprint& f, const Eigen::Vector2d& world_m) {
  return grid.ToGridCoords(world_m) - cv::Point2d(f.roi.tl());
}

// A filled cone (pie) of radius_cells around yaw, or the arc alone with thickness 1.
void DrawCone(cv::Mat& mask, cv::Point2d apex, double radius_cells, double yaw_rad,
              double width_rad, bool arc_only) {
  if (radius_cells < 0.5) return;
  const int r = static_cast<int>(std::lround(radius_cells * kFixedOne));
  const double start_deg = (yaw_rad - width_rad / 2) * kRadToDeg;
  const double end_deg = (yaw_rad + width_rad / 2) * kRadToDeg;
  cv::ellipse(mask, ToFixed(apex), cv::Size(r, r), 0, start_deg, end_deg, cv::Scalar(255),
              arc_only ? 1 : cv::FILLED, cv::LINE_8, kShift);
}

void AddSonarBeam(const OccupancyGrid& grid, Footprint& f, const Pose2D& sensor, double range_m,
                  const SonarModel& model) {
  const double res = grid.options().resolution_m;
  const cv::Point2d apex = InRoi(grid, f, sensor.position());
  const bool no_echo = range_m >= model.ranges.max_range_m;  // includes +inf, not NaN
  if (no_echo) {
    DrawCone(f.free, apex, model.ranges.max_range_m / res, sensor.yaw_rad,
             model.layout.beam_width_rad, false);
    return;
  }
  if (!sonar::IsEcho(range_m, model.ranges)) return;  // NaN, <= 0, below min: no information
  DrawCone(f.free, apex, range_m / res - 1, sensor.yaw_rad, model.layout.beam_width_rad, false);
  DrawCone(f.hit, apex, range_m / res, sensor.yaw_rad, model.layout.beam_width_rad, true);
}

void AddLadarRay(const OccupancyGrid& grid, Footprint& f, const Pose2D& sensor, double angle_rad,
                 double range_m, double range_max_m) {
  if (std::isnan(range_m) || range_m <= 0) return;
  const bool no_return = range_m >= range_max_m;  // includes +inf
  const double reach = no_return ? range_max_m : range_m;
  const double heading = sensor.yaw_rad + angle_rad;
  const Eigen::Vector2d end =
      sensor.position() + reach * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  const cv::Point2d from = InRoi(grid, f, sensor.position());
  const cv::Point2d to = InRoi(grid, f, end);
  cv::line(f.free, ToFixed(from), ToFixed(to), cv::Scalar(255), 1, cv::LINE_8, kShift);
  if (no_return) return;
  const cv::Point end_cell(static_cast<int>(std::lround(to.x)),
                           static_cast<int>(std::lround(to.y)));
  if (cv::Rect(cv::Point(), f.hit.size()).contains(end_cell)) {
    f.hit.at<std::uint8_t>(end_cell) = 255;
  }
}

}  // namespace

SonarModel SonarModel::Of(const robot::SonarLayout& layout) {
  SonarModel model;
  model.layout = layout;
  model.ranges = sonar::SonarOptions::Of(layout);
  return model;
}

void SonarModel::Validate() const {
  ranges.Validate();
  const double width = layout.beam_width_rad;
  if (!(width > 0 && width < M_PI)) {
    throw util::OptionError("SonarModel.layout.beam_width_rad", util::FormatNumber(width),
                            "must be in (0, pi)");
  }
}

bool ValidScan(const robot::LadarScan& scan) {
  return std::isfinite(scan.range_max_m) && scan.range_max_m > 0 &&
         scan.range_max_m <= kMaxLadarRangeM &&
         std::isfinite(scan.angle_min_rad) && std::isfinite(scan.angle_increment_rad);
}

Footprint SonarRingFootprint(const OccupancyGrid& grid, const Pose2D& robot_pose,
                             const robot::SonarRing& ring, const SonarModel& model) {
  double reach_m = 0.5;  // at least this, so that a compact ring's footprint keeps its size
  for (const robot::SonarMount& m : model.layout.mounts) {
    reach_m = std::max(reach_m, std::hypot(m.x_m, m.y_m));
  }
  Footprint f = EmptyFootprint(grid, robot_pose.position(), model.ranges.max_range_m + reach_m);
  if (f.empty()) return f;
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarMount& m = model.layout.mounts[static_cast<std::size_t>(i)];
    const Pose2D sensor = geometry::Compose(robot_pose, Pose2D{m.x_m, m.y_m, m.yaw_rad});
    AddSonarBeam(grid, f, sensor, ring[static_cast<std::size_t>(i)], model);
  }
  return f;
}

Footprint LadarScanFootprint(const OccupancyGrid& grid, const Pose2D& sensor_pose,
                             const robot::LadarScan& scan) {
  Footprint f = EmptyFootprint(grid, sensor_pose.position(), scan.range_max_m);
  if (f.empty()) return f;
  for (std::size_t j = 0; j < scan.ranges_m.size(); ++j) {
    const double angle = scan.angle_min_rad + static_cast<double>(j) * scan.angle_increment_rad;
    AddLadarRay(grid, f, sensor_pose, angle, scan.ranges_m[j], scan.range_max_m);
  }
  return f;
}

}  // namespace overwatch::map
