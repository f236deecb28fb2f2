#include "overwatch/core/map/occupancy_grid.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/core.hpp>

namespace overwatch::map {
namespace {

constexpr int kMaxSideCells = 20000;
constexpr long long kMaxCells = 4096LL * 4096LL;

[[noreturn]] void Reject(const char* field, double value, const std::string& allowed) {
  throw std::invalid_argument(std::string("GridOptions.") + field + " = " +
                              std::to_string(value) + ": must be " + allowed);
}

void RequireFinite(const char* field, double value) {
  if (!std::isfinite(value)) Reject(field, value, "finite");
}

void ValidateSize(const GridOptions& o) {
  const std::string side_range = "in [1, " + std::to_string(kMaxSideCells) + "]";
  if (o.width_cells < 1 || o.width_cells > kMaxSideCells) {
    Reject("width_cells", o.width_cells, side_range);
  }
  if (o.height_cells < 1 || o.height_cells > kMaxSideCells) {
    Reject("height_cells", o.height_cells, side_range);
  }
  if (static_cast<long long>(o.width_cells) * o.height_cells > kMaxCells) {
    Reject("height_cells", o.height_cells,
           "such that width_cells * height_cells <= " + std::to_string(kMaxCells));
  }
}

}  // namespace

void GridOptions::Validate() const {
  const std::pair<const char*, double> reals[] = {
      {"resolution_m", resolution_m},   {"origin_x_m", origin_x_m},
      {"origin_y_m", origin_y_m},       {"hit_log_odds", hit_log_odds},
      {"miss_log_odds", miss_log_odds}, {"min_log_odds", min_log_odds},
      {"max_log_odds", max_log_odds}};
  for (const auto& [field, value] : reals) RequireFinite(field, value);
  if (resolution_m < 0.001 || resolution_m > 100) {
    Reject("resolution_m", resolution_m, "in [0.001, 100]");
  }
  ValidateSize(*this);
  if (hit_log_odds <= 0) Reject("hit_log_odds", hit_log_odds, "> 0");
  if (miss_log_odds >= 0) Reject("miss_log_odds", miss_log_odds, "< 0");
  if (min_log_odds >= 0) Reject("min_log_odds", min_log_odds, "< 0");
  if (max_log_odds <= 0) Reject("max_log_odds", max_log_odds, "> 0");
}

OccupancyGrid::OccupancyGrid(const GridOptions& options) : options_(options) {
  options_.Validate();
  log_odds_ = cv::Mat::zeros(height(), width(), CV_32FC1);
  known_ = cv::Mat::zeros(height(), width(), CV_8UC1);
}

OccupancyGrid::OccupancyGrid(const OccupancyGrid& other)
    : options_(other.options_), log_odds_(other.log_odds_.clone()), known_(other.known_.clone()) {}

OccupancyGrid& OccupancyGrid::operator=(const OccupancyGrid& other) {
  if (this != &other) {
    options_ = other.options_;
    log_odds_ = other.log_odds_.clone();
    known_ = other.known_.clone();
  }
  return *this;
}

std::optional<cv::Point> OccupancyGrid::CellOf(const Eigen::Vector2d& world_m) const {
  const double cx = std::floor((world_m.x() - options_.origin_x_m) / options_.resolution_m);
  const double cy = std::floor((world_m.y() - options_.origin_y_m) / options_.resolution_m);
  if (!(cx >= 0 && cx < width() && cy >= 0 && cy < height())) return std::nullopt;  // NaN too
  return cv::Point(static_cast<int>(cx), static_cast<int>(cy));
}

Eigen::Vector2d OccupancyGrid::CentreOf(cv::Point cell) const {
  return {options_.origin_x_m + (cell.x + 0.5) * options_.resolution_m,
          options_.origin_y_m + (cell.y + 0.5) * options_.resolution_m};
}

cv::Point2d OccupancyGrid::ToGridCoords(const Eigen::Vector2d& world_m) const {
  return {(world_m.x() - options_.origin_x_m) / options_.resolution_m - 0.5,
          (world_m.y() - options_.origin_y_m) / options_.resolution_m - 0.5};
}

bool OccupancyGrid::IsKnown(cv::Point cell) const {
  assert(bounds().contains(cell));
  return known_.at<std::uint8_t>(cell) != 0;
}

double OccupancyGrid::LogOdds(cv::Point cell) const {
  assert(bounds().contains(cell));
  return log_odds_.at<float>(cell);
}

double OccupancyGrid::Probability(cv::Point cell) const {
  return 1.0 / (1.0 + std::exp(-LogOdds(cell)));
}

void OccupancyGrid::Update(const cv::Rect& roi, const cv::Mat& free_mask,
                           const cv::Mat& hit_mask) {
  assert((roi & bounds()) == roi);
  assert(free_mask.type() == CV_8UC1 && free_mask.size() == roi.size());
  assert(hit_mask.type() == CV_8UC1 && hit_mask.size() == roi.size());
  if (roi.empty()) return;
  cv::Mat cells = log_odds_(roi);
  cv::Mat free_only;
  cv::bitwise_and(free_mask, ~hit_mask, free_only);
  cv::add(cells, cv::Scalar(options_.miss_log_odds), cells, free_only);
  cv::add(cells, cv::Scalar(options_.hit_log_odds), cells, hit_mask);
  cv::min(cells, options_.max_log_odds, cells);
  cv::max(cells, options_.min_log_odds, cells);
  cv::Mat touched;
  cv::bitwise_or(free_mask, hit_mask, touched);
  known_(roi).setTo(255, touched);
}

std::vector<std::int8_t> OccupancyGrid::ToOccupancyData() const {
  // Log-odds lie in [min, max]: quantise them to 256 levels and look the percentages up, which
  // is within 1 of round(100 p) and avoids float temporaries the size of the grid.
  const double span = options_.max_log_odds - options_.min_log_odds;
  cv::Mat lut(1, 256, CV_8SC1);
  for (int i = 0; i < 256; ++i) {
    const double l = options_.min_log_odds + span * i / 255.0;
    lut.at<std::int8_t>(i) = static_cast<std::int8_t>(std::lround(100.0 / (1.0 + std::exp(-l))));
  }
  cv::Mat level, data;
  log_odds_.convertTo(level, CV_8UC1, 255.0 / span, -255.0 * options_.min_log_odds / span);
  cv::LUT(level, lut, data);
  data.setTo(-1, known_ == 0);
  assert(data.isContinuous());
  return std::vector<std::int8_t>(data.ptr<std::int8_t>(), data.ptr<std::int8_t>() + data.total());
}

}  // namespace overwatch::map
