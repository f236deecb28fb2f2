#include "overwatch/core/vision/waypoint.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "color_rules.hpp"
#include "column_ops.hpp"
#include "perception_steps.hpp"

namespace overwatch::vision {
namespace {

void RequireInRange(int value, int lo, int hi, const char* field) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string("WayPointOptions.") + field + " = " +
                                std::to_string(value) + ": must be in [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "]");
  }
}

// Pass 1: red and blue pixels per cell, then which cells have enough of each nearby.
void BuildCheckerCells(const cv::Mat& labels, detail::WayPointScratch& s) {
  const int cell = s.cells.geometry().cell_px;  // <= 8 rows: the packed nibbles cannot overflow
  for (int cell_row = 0; cell_row < s.cells.rows(); ++cell_row) {
    std::fill(s.column_counts.begin(), s.column_counts.end(), std::uint8_t{0});
    const int y_end = std::min(labels.rows, (cell_row + 1) * cell);
    for (int y = cell_row * cell; y < y_end; ++y) {
      detail::CountRedBlue(labels.ptr<std::uint8_t>(y), labels.cols, s.column_counts.data());
    }
    s.cells.AddCellRow(cell_row, s.column_counts.data());
  }
  s.cells.ComputeSupport();
}

// Pass 2: candidate pixels counted into bins, band by band.
void CountCandidatesIntoBins(const cv::Mat& labels, detail::WayPointScratch& s) {
  const int cell = s.cells.geometry().cell_px;
  int need_row = -1;
  for (int y = 0; y < labels.rows;) {
    const detail::Band band = detail::BandFrom(y, s.bins.bin_size().height, labels.rows);
    std::fill(s.count.begin(), s.count.end(), std::uint16_t{0});
    std::fill(s.row_sum.begin(), s.row_sum.end(), std::uint16_t{0});
    for (; y < band.end; ++y) {
      if (y / cell != need_row) s.cells.NeedRow(need_row = y / cell, s.need.data());
      detail::CountCandidates(labels.ptr<std::uint8_t>(y), s.need.data(), labels.cols,
                              static_cast<std::uint16_t>(y - band.begin), s.count.data(),
                              s.row_sum.data());
    }
    s.bins.AddCounts(band.begin, s.count.data(), s.row_sum.data());
  }
}

void WriteCandidateMask(const cv::Mat& labels, detail::WayPointScratch& s, cv::Mat& mask) {
  mask.create(labels.size(), CV_8UC1);
  const int cell = s.cells.geometry().cell_px;
  for (int y = 0; y < labels.rows; ++y) {
    if (y % cell == 0) s.cells.NeedRow(y / cell, s.need.data());
    detail::CandidateMask(labels.ptr<std::uint8_t>(y), s.need.data(), labels.cols,
                          mask.ptr<std::uint8_t>(y));
  }
}

WayPointEstimate EstimateFromBins(const detail::BinGrid& bins, const WayPointOptions& options,
                                  const cv::Size& size) {
  WayPointEstimate e;
  const detail::BinSums total = bins.Total();
  e.total_hits = static_cast<int>(total.count);
  if (total.count == 0) return e;
  e.centroid = {total.sum_x / total.count, total.sum_y / total.count};
  const detail::BinSums& best = bins.at(bins.FullestBin());
  e.max_bin_hits = static_cast<int>(best.count);
  e.best_bin = {best.sum_x / best.count, best.sum_y / best.count};
  const bool enough = e.total_hits >= ScaleCount(options.min_total_hits, size) &&
                      e.max_bin_hits >= ScaleCount(options.min_bin_hits, size);
  e.status = enough ? DetectionStatus::kFound : DetectionStatus::kNotEnoughPixels;
  return e;
}

}  // namespace

void WayPointOptions::Validate() const {
  detail::ValidateNested(color, "WayPointOptions.color");
  RequireInRange(bin_px, 1, 1000, "bin_px");
  RequireInRange(checker_radius_px, 1, 100, "checker_radius_px");
  RequireInRange(min_checker_support, 1, 1000, "min_checker_support");
  RequireInRange(min_total_hits, 1, 1 << 30, "min_total_hits");
  RequireInRange(min_bin_hits, 1, 1 << 30, "min_bin_hits");
}

namespace detail {

WayPointEstimate EstimateWayPoint(const cv::Mat& labels, const WayPointOptions& options,
                                  WayPointScratch& scratch, cv::Mat* candidates) {
  const cv::Size size = labels.size();
  const auto width = static_cast<std::size_t>(size.width);
  scratch.column_counts.resize(width);
  scratch.need.resize(width);
  scratch.count.resize(width);
  scratch.row_sum.resize(width);
  scratch.cells.Reset(size, MakeCheckerGeometry(ScalePx(options.checker_radius_px, size),
                                                ScaleCount(options.min_checker_support, size)));
  const int bin = ScalePx(options.bin_px, size);
  scratch.bins.Reset(size, cv::Size(bin, bin));
  BuildCheckerCells(labels, scratch);
  CountCandidatesIntoBins(labels, scratch);
  if (candidates != nullptr) WriteCandidateMask(labels, scratch, *candidates);
  return EstimateFromBins(scratch.bins, options, size);
}

}  // namespace detail

WayPointEstimate FindWayPoint(const cv::Mat& rgb, const WayPointOptions& options) {
  detail::RequireRgbImage(rgb, "FindWayPoint");
  options.Validate();
  cv::Mat labels;
  detail::LabelImage(rgb, detail::MakeColorRules(options.color, options.color), labels);
  detail::WayPointScratch scratch;
  return detail::EstimateWayPoint(labels, options, scratch);
}

cv::Mat CheckerboardCandidates(const cv::Mat& rgb, const WayPointOptions& options) {
  detail::RequireRgbImage(rgb, "CheckerboardCandidates");
  options.Validate();
  cv::Mat labels, mask;
  detail::LabelImage(rgb, detail::MakeColorRules(options.color, options.color), labels);
  detail::WayPointScratch scratch;
  detail::EstimateWayPoint(labels, options, scratch, &mask);
  return mask;
}

}  // namespace overwatch::vision
