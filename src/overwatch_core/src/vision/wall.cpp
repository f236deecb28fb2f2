#include "overwatch/core/vision/wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "color_rules.hpp"
#include "overwatch/util/require.hpp"
#include "perception_steps.hpp"

namespace overwatch::vision {
namespace {

void RequireInRange(int value, int lo, int hi, const char* field) {
  util::RequireInRange(std::string("WallOptions.") + field, value, util::Range::Closed(lo, hi));
}

// One column of cells inside the search region, summarised.
struct CellColumn {
  int col = 0;
  double centre_x = 0;
  int best_row = -1;       // the wall cell with the most yellow (ties: the lower one)
  std::int64_t yellow = 0; // yellow pixels in the column's wall cells
  int wall_cells = 0;
};

CellColumn SummariseColumn(const WallCells& cells, int col) {
  CellColumn column;
  column.col = col;
  const cv::Rect first = cells.CellRect(0, col);
  column.centre_x = first.x + (first.width - 1) / 2.0;
  int best_count = -1;
  for (int row = 0; row < cells.yellow_count.rows; ++row) {
    if (!cells.IsWall(row, col)) continue;
    const int count = cells.yellow_count.at<int>(row, col);
    column.yellow += count;
    ++column.wall_cells;
    if (count >= best_count) {
      best_count = count;
      column.best_row = row;
    }
  }
  return column;
}

// True when column a is a better answer than column b for an endpoint at waypoint_x.
bool Nearer(const CellColumn& a, const CellColumn& b, double waypoint_x) {
  const double da = std::abs(a.centre_x - waypoint_x);
  const double db = std::abs(b.centre_x - waypoint_x);
  if (da != db) return da < db;
  if (a.yellow != b.yellow) return a.yellow > b.yellow;
  return a.col < b.col;
}

// The region [lo, hi] clamped to the image, in increasing order.
std::pair<int, int> Region(const WallSearch& search, int width) {
  const int lo = std::clamp(search.lo_x, 0, width - 1);
  const int hi = search.hi_x < 0 ? width - 1 : std::clamp(search.hi_x, 0, width - 1);
  return {std::min(lo, hi), std::max(lo, hi)};
}

}  // namespace

void WallOptions::Validate() const {
  detail::ValidateNested(color, "WallOptions.color");
  RequireInRange(cell_width_px, 1, 1000, "cell_width_px");
  RequireInRange(cell_height_px, 1, 1000, "cell_height_px");
  RequireInRange(min_yellow_per_cell, 0, cell_width_px * cell_height_px - 1,
                 "min_yellow_per_cell");
}

cv::Rect WallCells::CellRect(int row, int col) const {
  const cv::Rect cell(col * cell_px.width, row * cell_px.height, cell_px.width, cell_px.height);
  return cell & cv::Rect(cv::Point(0, 0), image_px);
}

bool WallCells::IsWall(int row, int col) const {
  const std::int64_t count = yellow_count.at<int>(row, col);
  const std::int64_t area = CellRect(row, col).area();
  return count * reference_cell_area_px > static_cast<std::int64_t>(min_yellow_per_cell) * area;
}

namespace detail {

void WallCellStream::Begin(cv::Size image, const WallOptions& options) {
  image_ = image;
  cells_.Reset(image, cv::Size(ScalePx(options.cell_width_px, image),
                               ScalePx(options.cell_height_px, image)));
  counts_.assign(static_cast<std::size_t>(image.width), 0);
  band_ = BandFrom(0, cells_.bin_size().height, image.height);
}

std::uint16_t* WallCellStream::SinkForRow(int y) {
  if (y >= band_.end) {
    cells_.AddCounts(band_.begin, counts_.data(), nullptr);
    std::fill(counts_.begin(), counts_.end(), std::uint16_t{0});
    band_ = BandFrom(y, cells_.bin_size().height, image_.height);
  }
  return counts_.data();
}

WallCells WallCellStream::End(const WallOptions& options) {
  cells_.AddCounts(band_.begin, counts_.data(), nullptr);
  WallCells out;
  out.image_px = image_;
  out.cell_px = cells_.bin_size();
  out.min_yellow_per_cell = options.min_yellow_per_cell;
  out.reference_cell_area_px = options.cell_width_px * options.cell_height_px;
  out.yellow_count.create(cells_.rows(), cells_.cols(), CV_32SC1);
  for (int i = 0; i < cells_.size(); ++i) {
    out.yellow_count.at<int>(i / cells_.cols(), i % cells_.cols()) =
        static_cast<int>(cells_.at(i).count);
  }
  const double yellow = static_cast<double>(cells_.Total().count);
  out.percent_yellow = 100.0 * yellow / (static_cast<double>(image_.width) * image_.height);
  return out;
}

}  // namespace detail

WallCells CountWallCells(const cv::Mat& rgb, const WallOptions& options) {
  detail::RequireRgbImage(rgb, "CountWallCells");
  options.Validate();
  thread_local cv::Mat labels;  // per-thread buffers, reused from call to call
  thread_local detail::WallCellStream stream;
  stream.Begin(rgb.size(), options);
  detail::ClassifyFrame(rgb, detail::MakeColorRules(options.color, options.color), labels,
                        nullptr, &stream);
  return stream.End(options);
}

WallEstimate FindNearestWall(const WallCells& cells, const WallSearch& search) {
  WallEstimate e;
  e.percent_yellow = cells.percent_yellow;
  if (cells.image_px.width <= 0 || cells.yellow_count.empty()) return e;
  const auto [lo, hi] = Region(search, cells.image_px.width);
  CellColumn best;
  for (int col = 0; col < cells.yellow_count.cols; ++col) {
    const CellColumn column = SummariseColumn(cells, col);
    if (column.centre_x < lo || column.centre_x > hi || column.wall_cells == 0) continue;
    e.wall_cells += column.wall_cells;
    if (best.best_row < 0 || Nearer(column, best, search.waypoint_x)) best = column;
  }
  if (best.best_row < 0) return e;
  const cv::Rect cell = cells.CellRect(best.best_row, best.col);
  e.status = DetectionStatus::kFound;
  e.wall_point = {cell.x + cell.width / 2, cell.y + cell.height / 2};
  e.wall_x = best.centre_x < search.waypoint_x ? cell.x + cell.width - 1 : cell.x;
  return e;
}

WallEstimate FindNearestWall(const cv::Mat& rgb, const WallSearch& search,
                             const WallOptions& options) {
  return FindNearestWall(CountWallCells(rgb, options), search);
}

}  // namespace overwatch::vision
