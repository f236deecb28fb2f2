#include "overwatch/core/vision/waypoint.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "color_rules.hpp"
#include "overwatch/util/require.hpp"
#include "perception_steps.hpp"
#include "row_kernels.hpp"

namespace overwatch::vision {
namespace {

void RequireInRange(int value, int lo, int hi, const char* field) {
  util::RequireInRange(std::string("WayPointOptions.") + field, value, util::Range::Closed(lo, hi));
}

// Candidate pixels counted into bins, band by band; cell rows without any possible candidate
// (no need bit set) are skipped.
void CountCandidatesIntoBins(const cv::Mat& labels, detail::WayPointScratch& s) {
  const detail::CheckerCells& cells = s.checker.cells();
  const int cell = cells.geometry().cell_px;
  int need_row = -1;
  bool any_need = false;
  for (int y = 0; y < labels.rows;) {
    const detail::Band band = detail::BandFrom(y, s.bins.bin_size().height, labels.rows);
    bool counted = false;  // the band's sums are non-zero only when one of its rows is counted
    for (; y < band.end; ++y) {
      if (y / cell != need_row) any_need = cells.NeedRow(need_row = y / cell, s.need.data());
      if (!any_need) continue;
      if (!counted) {
        std::fill(s.count.begin(), s.count.end(), std::uint16_t{0});
        std::fill(s.row_sum.begin(), s.row_sum.end(), std::uint16_t{0});
        counted = true;
      }
      detail::CountCandidatesRow(labels.ptr<std::uint8_t>(y), s.need.data(), labels.cols,
                                 static_cast<std::uint16_t>(y - band.begin), s.count.data(),
                                 s.row_sum.data());
    }
    if (counted) s.bins.AddCounts(band.begin, s.count.data(), s.row_sum.data());
  }
}

void WriteCandidateMask(const cv::Mat& labels, detail::WayPointScratch& s, cv::Mat& mask) {
  mask.create(labels.size(), CV_8UC1);
  const int cell = s.checker.cells().geometry().cell_px;
  for (int y = 0; y < labels.rows; ++y) {
    if (y % cell == 0) s.checker.cells().NeedRow(y / cell, s.need.data());
    const std::uint8_t* label = labels.ptr<std::uint8_t>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) out[x] = (label[x] & s.need[x]) != 0 ? 255 : 0;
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

// The classification sweep for FindWayPoint alone.
void ClassifyForWayPoint(const cv::Mat& rgb, const WayPointOptions& options, cv::Mat& labels,
                         detail::WayPointScratch& scratch) {
  scratch.checker.Begin(rgb.size(), options);
  detail::ClassifyFrame(rgb, detail::MakeColorRules(options.color, options.color), labels,
                        &scratch.checker, nullptr);
  scratch.checker.End();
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

void CheckerCellStream::Begin(cv::Size image, const WayPointOptions& options) {
  cells_.Reset(image, MakeCheckerGeometry(ScalePx(options.checker_radius_px, image),
                                          ScaleCount(options.min_checker_support, image)));
  counts_.assign(static_cast<std::size_t>(image.width), 0);
  cell_row_ = -1;
}

std::uint8_t* CheckerCellStream::SinkForRow(int y) {
  // A cell row is at most 8 image rows, so the packed nibble counts cannot overflow.
  const int cell_row = y / cells_.geometry().cell_px;
  if (cell_row != cell_row_) {
    if (cell_row_ >= 0 && cells_.AddCellRow(cell_row_, counts_.data())) {
      std::fill(counts_.begin(), counts_.end(), std::uint8_t{0});
    }
    cell_row_ = cell_row;
  }
  return counts_.data();
}

void CheckerCellStream::End() {
  if (cell_row_ >= 0) cells_.AddCellRow(cell_row_, counts_.data());
  cells_.ComputeSupport();
}

WayPointEstimate EstimateWayPoint(const cv::Mat& labels, const WayPointOptions& options,
                                  WayPointScratch& scratch, cv::Mat* candidates) {
  const cv::Size size = labels.size();
  const auto width = static_cast<std::size_t>(size.width);
  scratch.need.resize(width);
  scratch.count.resize(width);
  scratch.row_sum.resize(width);
  const int bin = ScalePx(options.bin_px, size);
  scratch.bins.Reset(size, cv::Size(bin, bin));
  CountCandidatesIntoBins(labels, scratch);
  if (candidates != nullptr) WriteCandidateMask(labels, scratch, *candidates);
  return EstimateFromBins(scratch.bins, options, size);
}

}  // namespace detail

WayPointEstimate FindWayPoint(const cv::Mat& rgb, const WayPointOptions& options) {
  detail::RequireRgbImage(rgb, "FindWayPoint");
  options.Validate();
  thread_local cv::Mat labels;  // per-thread buffers, reused from call to call
  thread_local detail::WayPointScratch scratch;
  ClassifyForWayPoint(rgb, options, labels, scratch);
  return detail::EstimateWayPoint(labels, options, scratch);
}

cv::Mat CheckerboardCandidates(const cv::Mat& rgb, const WayPointOptions& options) {
  detail::RequireRgbImage(rgb, "CheckerboardCandidates");
  options.Validate();
  cv::Mat labels, mask;
  detail::WayPointScratch scratch;
  ClassifyForWayPoint(rgb, options, labels, scratch);
  detail::EstimateWayPoint(labels, options, scratch, &mask);
  return mask;
}

}  // namespace overwatch::vision
