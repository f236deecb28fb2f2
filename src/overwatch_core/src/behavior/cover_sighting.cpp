#include "overwatch/core/behavior/cover_sighting.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "overwatch/core/vision/color.hpp"
#include "overwatch/core/vision/detection.hpp"

namespace overwatch::behavior {
namespace {

// A contiguous stretch of wall columns on one wall. lo_hidden / hi_hidden: the stretch ends
// there because a nearer wall covers the next columns (the wall may go on behind it).
struct Run {
  int lo_x;
  int hi_x;
  bool lo_hidden = false;
  bool hi_hidden = false;
};

// Two neighbouring wall columns whose floor points lie farther apart than this are two walls,
// one seen past the end of the other (kSplitFraction of the range: one pixel row of the wall's
// foot is about 4 % of the range at 12 m, so the row's noise stays well inside it).
constexpr double kSplitMinM = 0.5;
constexpr double kSplitFraction = 0.2;

struct FrameContext {
  const cv::Mat& yellow;  // CV_8UC1
  const cv::Mat& column_yellow;  // CV_32SC1 1 x cols: 255 x the yellow pixels of each column
  const vision::WallCells& cells;  // FindNearestWall's cells of the frame
  const CameraPose& camera;
  const robot::CameraConfig& calibration;
  double focal_px;
  int min_column_px;  // yellow pixels a column needs to count as wall
};

int YellowCount(const FrameContext& ctx, int x) { return ctx.column_yellow.at<int>(x) / 255; }

// The yellow column nearest x within reach_px and inside [lo_x, hi_x] (FindNearestWall reports a
// cell's edge, which need not be yellow itself, and a cell may straddle the last piece's run).
std::optional<int> NearestWallColumn(const FrameContext& ctx, int x, int reach_px, int lo_x,
                                     int hi_x) {
  for (int d = 0; d <= reach_px; ++d) {
    for (int c : {x - d, x + d}) {
      if (c >= lo_x && c <= hi_x && YellowCount(ctx, c) >= ctx.min_column_px) return c;
    }
  }
  return std::nullopt;
}

std::optional<int> LowestYellowRow(const cv::Mat& yellow, int x) {
  for (int y = yellow.rows - 1; y >= 0; --y) {
    if (yellow.at<std::uint8_t>(y, x) != 0) return y;
  }
  return std::nullopt;
}

// Where the wall's foot in column x stands on the floor; empty when the foot is below the image.
std::optional<Eigen::Vector2d> ColumnFloorPoint(const FrameContext& ctx, int x) {
  const std::optional<int> row = LowestYellowRow(ctx.yellow, x);
  if (!row || *row >= ctx.yellow.rows - 1) return std::nullopt;
  const std::optional<double> depth =
      FloorDepthBelowRow(*row, ctx.yellow.rows, ctx.focal_px, ctx.calibration.mount_height_m);
  if (!depth) return std::nullopt;
  return PointOnRay(ctx.camera, *depth, ColumnAngle(x, ctx.yellow.cols, ctx.calibration.hfov_rad));
}

// Extends the run from `from` one column at a time in direction step (-1 or +1) while the
// columns are wall and their feet do not jump to another wall; sets *hidden when it stops at a
// nearer wall. Columns without a visible foot neither split nor move the reference point.
int Extend(const FrameContext& ctx, int from, int step, bool* hidden) {
  std::optional<Eigen::Vector2d> last = ColumnFloorPoint(ctx, from);
  int x = from;
  while (x + step >= 0 && x + step < ctx.yellow.cols &&
         YellowCount(ctx, x + step) >= ctx.min_column_px) {
    const std::optional<Eigen::Vector2d> next = ColumnFloorPoint(ctx, x + step);
    if (last && next) {
      const double range = (*last - ctx.camera.position).norm();
      if ((*next - *last).norm() > std::max(kSplitMinM, kSplitFraction * range)) {
        *hidden = (*next - ctx.camera.position).norm() < range;
        break;
      }
    }
    if (next) last = next;
    x += step;
  }
  return x;
}

// The run of wall columns on the same wall as column x (a wall column).
Run TraceRun(const FrameContext& ctx, int x) {
  Run run{x, x};
  run.lo_x = Extend(ctx, x, -1, &run.lo_hidden);
  run.hi_x = Extend(ctx, x, +1, &run.hi_hidden);
  return run;
}

// Floor points of the run's columns; columns whose wall foot is below the image are skipped.
std::vector<cv::Point2f> FloorPoints(const FrameContext& ctx, const Run& run) {
  std::vector<cv::Point2f> points;
  for (int x = run.lo_x; x <= run.hi_x; ++x) {
    if (const std::optional<Eigen::Vector2d> p = ColumnFloorPoint(ctx, x)) {
      points.emplace_back(static_cast<float>(p->x()), static_cast<float>(p->y()));
    }
  }
  return points;
}

// Where the ray through column x meets the fitted wall line; the nearest floor point when the
// ray runs (almost) along the line.
Eigen::Vector2d EndOnLine(const FrameContext& ctx, const cv::Vec4f& line, int x,
                          const Eigen::Vector2d& fallback) {
  const double angle = ColumnAngle(x, ctx.yellow.cols, ctx.calibration.hfov_rad);
  const Eigen::Vector2d origin = ctx.camera.position;
  const Eigen::Vector2d ray(std::cos(ctx.camera.yaw_rad + angle),
                            std::sin(ctx.camera.yaw_rad + angle));
  const Eigen::Vector2d dir(line[0], line[1]);
  const Eigen::Vector2d point(line[2], line[3]);
  const double denom = ray.x() * dir.y() - ray.y() * dir.x();
  if (std::abs(denom) < 0.1) return fallback;
  const Eigen::Vector2d d = point - origin;
  const double t = (d.x() * dir.y() - d.y() * dir.x()) / denom;
  return t > 0 ? origin + t * ray : fallback;
}

std::optional<CoverPiece> MeasurePiece(const FrameContext& ctx, const Run& run, bool left_side) {
  const std::vector<cv::Point2f> points = FloorPoints(ctx, run);
  if (points.size() < 3) return std::nullopt;
  cv::Vec4f line;
  cv::fitLine(points, line, cv::DIST_HUBER, 0, 0.01, 0.01);
  CoverPiece piece;
  piece.near_x_px = left_side ? run.hi_x : run.lo_x;
  piece.far_x_px = left_side ? run.lo_x : run.hi_x;
  const cv::Point2f first = left_side ? points.back() : points.front();
  const cv::Point2f last = left_side ? points.front() : points.back();
  piece.near_end = EndOnLine(ctx, line, piece.near_x_px, {first.x, first.y});
  piece.far_end = EndOnLine(ctx, line, piece.far_x_px, {last.x, last.y});
  const int last_col = ctx.yellow.cols - 1;
  const bool near_hidden = left_side ? run.hi_hidden : run.lo_hidden;
  const bool far_hidden = left_side ? run.lo_hidden : run.hi_hidden;
  piece.near_end_cut = near_hidden || piece.near_x_px == 0 || piece.near_x_px == last_col;
  piece.far_end_cut = far_hidden || piece.far_x_px == 0 || piece.far_x_px == last_col;
  return piece;
}

// One side of the beacon: [lo, hi] shrinks away from the beacon past each piece found.
void SearchSide(const FrameContext& ctx, const cv::Mat& rgb, double beacon_x, bool left_side,
                const vision::WallOptions& options, int max_pieces, std::vector<CoverPiece>& out) {
  const int last_col = rgb.cols - 1;
  const int edge = std::clamp(static_cast<int>(std::lround(beacon_x)), 0, last_col);
  vision::WallSearch search{left_side ? 0 : edge, left_side ? edge : last_col, beacon_x};
  for (int i = 0; i < max_pieces && search.lo_x <= search.hi_x; ++i) {
    const vision::WallEstimate wall = vision::FindNearestWall(ctx.cells, search);
    if (!wall.found() || wall.wall_x < 0) return;
    const int reach = 2 * vision::ScalePx(options.cell_width_px, rgb.size());
    const std::optional<int> column = NearestWallColumn(
        ctx, std::clamp(wall.wall_x, 0, last_col), reach, std::max(search.lo_x, 0),
        std::min(search.hi_x, last_col));
    if (!column) return;
    const Run run = TraceRun(ctx, *column);
    if (const auto piece = MeasurePiece(ctx, run, left_side)) out.push_back(*piece);
    if (left_side) {
      search.hi_x = run.lo_x - 1;
    } else {
      search.lo_x = run.hi_x + 1;
    }
  }
}

}  // namespace

std::vector<CoverPiece> FindCoverPieces(const cv::Mat& rgb, const CameraPose& camera,
                                        const robot::CameraConfig& calibration, double beacon_x_px,
                                        const vision::WallOptions& options, int max_pieces) {
  const vision::ColorMasks masks = vision::ClassifyImage(rgb, options.color);
  cv::Mat column_yellow;
  cv::reduce(masks.yellow, column_yellow, 0, cv::REDUCE_SUM, CV_32S);
  const vision::WallCells cells = vision::CountWallCells(rgb, options);
  const FrameContext ctx{masks.yellow, column_yellow, cells, camera, calibration,
                         FocalPx(rgb.cols, calibration.hfov_rad),
                         std::max(2, vision::ScalePx(4, rgb.size()))};
  std::vector<CoverPiece> pieces;
  if (beacon_x_px > 0) SearchSide(ctx, rgb, beacon_x_px, true, options, max_pieces, pieces);
  if (beacon_x_px < rgb.cols - 1) {
    SearchSide(ctx, rgb, beacon_x_px, false, options, max_pieces, pieces);
  }
  return pieces;
}

}  // namespace overwatch::behavior
