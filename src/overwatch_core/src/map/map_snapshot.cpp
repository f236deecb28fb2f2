#include "overwatch/core/map/map_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace overwatch::map {
namespace {

constexpr int kShift = 4;  // fixed-point bits for sub-pixel drawing
constexpr double kFixedOne = 1 << kShift;
constexpr double kRobotRadiusM = 0.35;

// Colour-blind-friendly, distinct on white, grey and black (RGB).
constexpr std::array<std::array<std::uint8_t, 3>, 8> kPalette = {{
    {230, 25, 75}, {0, 130, 200}, {60, 180, 75}, {245, 130, 48},
    {145, 30, 180}, {0, 170, 170}, {240, 50, 230}, {128, 128, 0},
}};

// Image position (sub-pixel, fixed point) of a world point.
cv::Point ToImage(const OccupancyGrid& grid, int ppc, double x_m, double y_m) {
  const GridOptions& g = grid.options();
  const double col = (x_m - g.origin_x_m) / g.resolution_m * ppc - 0.5;
  const double row = (grid.height() - (y_m - g.origin_y_m) / g.resolution_m) * ppc - 0.5;
  return {static_cast<int>(std::lround(col * kFixedOne)),
          static_cast<int>(std::lround(row * kFixedOne))};
}

cv::Mat RenderCells(const OccupancyGrid& grid, int ppc) {
  const GridOptions& g = grid.options();
  const double span = g.max_log_odds - g.min_log_odds;
  cv::Mat grey, unknown;
  grid.log_odds().convertTo(grey, CV_8UC1, -255.0 / span, 255.0 * g.max_log_odds / span);
  cv::compare(grid.known(), 0, unknown, cv::CMP_EQ);
  for (cv::Mat* m : {&grey, &unknown}) {
    cv::flip(*m, *m, 0);  // row 0 = north edge
    cv::resize(*m, *m, cv::Size(), ppc, ppc, cv::INTER_NEAREST);
  }
  cv::Mat rgb;
  cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
  rgb.setTo(cv::Scalar(kUnknownRgb[0], kUnknownRgb[1], kUnknownRgb[2]), unknown);
  return rgb;
}

std::vector<cv::Point> ToPolyline(const OccupancyGrid& grid, int ppc,
                                  const std::deque<TrackPoint>& path) {
  std::vector<cv::Point> points;
  points.reserve(path.size());
  for (const TrackPoint& p : path) points.push_back(ToImage(grid, ppc, p.x_m, p.y_m));
  return points;
}

void DrawPaths(cv::Mat& rgb, const OccupancyGrid& grid, const RobotTrack& track,
               cv::Scalar colour, const SnapshotOptions& o) {
  const int ppc = o.pixels_per_cell;
  const int thick = o.track_thickness_px;
  const auto line = [&](PositionSource s, int thickness) {
    const std::vector<cv::Point> pts = ToPolyline(grid, ppc, track.path(s));
    if (pts.size() >= 2) cv::polylines(rgb, pts, false, colour, thickness, cv::LINE_AA, kShift);
  };
  line(PositionSource::kOdometry, thick);
  line(PositionSource::kInu, std::max(1, thick / 2));
  for (const cv::Point& p : ToPolyline(grid, ppc, track.path(PositionSource::kGps))) {
    cv::circle(rgb, p, static_cast<int>(thick * kFixedOne), colour, cv::FILLED, cv::LINE_AA,
               kShift);
  }
}

void DrawRobot(cv::Mat& rgb, const OccupancyGrid& grid, const RobotTrack& track,
               cv::Scalar colour, const SnapshotOptions& o) {
  if (!track.pose) return;
  const Pose2D& pose = *track.pose;
  const int ppc = o.pixels_per_cell;
  const double radius_px = kRobotRadiusM / grid.options().resolution_m * ppc;
  const cv::Point centre = ToImage(grid, ppc, pose.x_m, pose.y_m);
  const cv::Point nose = ToImage(grid, ppc, pose.x_m + kRobotRadiusM * std::cos(pose.yaw_rad),
                                 pose.y_m + kRobotRadiusM * std::sin(pose.yaw_rad));
  const int r = static_cast<int>(std::lround(radius_px * kFixedOne));
  cv::circle(rgb, centre, r, colour, o.track_thickness_px, cv::LINE_AA, kShift);
  cv::line(rgb, centre, nose, colour, o.track_thickness_px, cv::LINE_AA, kShift);
}

}  // namespace

void SnapshotOptions::Validate() const {
  if (pixels_per_cell < 1 || pixels_per_cell > 16) {
    throw std::invalid_argument("SnapshotOptions.pixels_per_cell = " +
                                std::to_string(pixels_per_cell) + ": must be in [1, 16]");
  }
  if (track_thickness_px < 1 || track_thickness_px > 16) {
    throw std::invalid_argument("SnapshotOptions.track_thickness_px = " +
                                std::to_string(track_thickness_px) + ": must be in [1, 16]");
  }
}

cv::Vec3b TrackColour(std::size_t robot_index) {
  const auto& c = kPalette[robot_index % kPalette.size()];
  return {c[0], c[1], c[2]};
}

cv::Mat RenderSnapshot(const OccupancyGrid& grid, const std::vector<RobotTrack>& tracks,
                       const SnapshotOptions& options) {
  options.Validate();
  cv::Mat rgb = RenderCells(grid, options.pixels_per_cell);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const cv::Vec3b c = TrackColour(i);
    const cv::Scalar colour(c[0], c[1], c[2]);
    DrawPaths(rgb, grid, tracks[i], colour, options);
    if (options.draw_robots) DrawRobot(rgb, grid, tracks[i], colour, options);
  }
  return rgb;
}

cv::Mat RenderSnapshot(const SharedMap& map, const SnapshotOptions& options) {
  return RenderSnapshot(map.grid(), map.tracks(), options);
}

void DrawCoverSegments(cv::Mat& rgb, const OccupancyGrid& grid,
                       const std::vector<CoverSegment>& segments, int ppc) {
  const double metre_px = ppc / grid.options().resolution_m;
  const int width = std::max(2, static_cast<int>(std::lround(0.12 * metre_px)));
  const cv::Scalar fill(kCoverRgb[0], kCoverRgb[1], kCoverRgb[2]);
  const cv::Scalar ink(0, 0, 0);
  for (const CoverSegment& s : segments) {
    const cv::Point a = ToImage(grid, ppc, s.a.x(), s.a.y());
    const cv::Point b = ToImage(grid, ppc, s.b.x(), s.b.y());
    cv::line(rgb, a, b, ink, width + 2, cv::LINE_AA, kShift);
    cv::line(rgb, a, b, fill, width, cv::LINE_AA, kShift);
    const int r = static_cast<int>(std::lround((width + 2) * kFixedOne));
    if (s.a_cut) cv::circle(rgb, a, r, ink, 1, cv::LINE_AA, kShift);
    if (s.b_cut) cv::circle(rgb, b, r, ink, 1, cv::LINE_AA, kShift);
  }
}

void WriteSnapshotPng(const std::string& path, const cv::Mat& rgb) {
  const std::string suffix = ".png";
  if (path.size() < suffix.size() ||
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0) {
    throw SnapshotWriteError("map snapshot " + path + ": the file name must end in .png");
  }
  if (rgb.empty() || rgb.type() != CV_8UC3) {
    throw SnapshotWriteError("map snapshot " + path + ": image is not CV_8UC3 RGB");
  }
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  bool written = false;
  try {
    written = cv::imwrite(path, bgr);
  } catch (const cv::Exception& e) {
    throw SnapshotWriteError("map snapshot " + path + ": " + e.what());
  }
  if (!written) throw SnapshotWriteError("map snapshot " + path + ": cannot be written");
}

}  // namespace overwatch::map
