#include "overwatch/core/vision/movement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "color_rules.hpp"
#include "perception_steps.hpp"
#include "row_kernels.hpp"

namespace overwatch::vision {
namespace {

// The largest equation (1) distance between two RGB pixels, sqrt(3) * 255.
constexpr double kMaxDistance = 441.7;

[[noreturn]] void ThrowField(const char* field, const std::string& value, const char* range) {
  throw std::invalid_argument(std::string("MovementOptions.") + field + " = " + value +
                              ": must be " + range);
}

MovementEstimate EstimateFromBins(const detail::BinGrid& bins, const MovementOptions& options,
                                  const cv::Size& size) {
  MovementEstimate e;
  const detail::BinSums total = bins.Total();
  e.average_diff = total.value / (static_cast<double>(size.width) * size.height);
  for (int i = 0; i < bins.size(); ++i) {
    const double mean = bins.at(i).value / bins.BinRect(i).area();
    e.max_bin_average_diff = std::max(e.max_bin_average_diff, mean);
  }
  e.moving_pixels = static_cast<int>(total.count);
  if (total.count > 0) e.centroid = {total.sum_x / total.count, total.sum_y / total.count};
  e.detected = e.moving_pixels >= ScaleCount(options.min_moving_pixels, size) &&
               e.max_bin_average_diff - e.average_diff > options.min_bin_average;
  return e;
}

void RequireFramePair(const cv::Mat& previous, const cv::Mat& current) {
  detail::RequireRgbImage(previous, "LookForMovement: previous");
  detail::RequireRgbImage(current, "LookForMovement: current");
  if (previous.size() != current.size()) {
    throw std::invalid_argument("LookForMovement: previous is " +
                                std::to_string(previous.cols) + "x" +
                                std::to_string(previous.rows) + " but current is " +
                                std::to_string(current.cols) + "x" +
                                std::to_string(current.rows));
  }
}

}  // namespace

void MovementOptions::Validate() const {
  if (!(moving_distance > 0 && moving_distance <= 442)) {
    ThrowField("moving_distance", std::to_string(moving_distance), "in (0, 442]");
  }
  if (bin_px < 1 || bin_px > 1000) ThrowField("bin_px", std::to_string(bin_px), "in [1, 1000]");
  if (min_moving_pixels < 1) {
    ThrowField("min_moving_pixels", std::to_string(min_moving_pixels), ">= 1");
  }
  if (!(min_bin_average >= 0 && min_bin_average <= kMaxDistance)) {
    ThrowField("min_bin_average", std::to_string(min_bin_average), "in [0, 441.7]");
  }
}

namespace detail {

MovementEstimate EstimateMovement(const cv::Mat& previous, const cv::Mat& current,
                                  const MovementOptions& options, MovementScratch& s) {
  const cv::Size size = current.size();
  const int bin = ScalePx(options.bin_px, size);
  s.bins.Reset(size, cv::Size(bin, bin));
  const auto width = static_cast<std::size_t>(size.width);
  s.distance.resize(width);
  s.moving.resize(width);
  s.row_sum.resize(width);
  // D > T  <=>  D^2 > T^2  <=>  D^2 > floor(T^2) for the integer D^2.
  const auto threshold_sq =
      static_cast<std::int32_t>(std::floor(options.moving_distance * options.moving_distance));
  const DistanceColumns columns{s.distance.data(), s.moving.data(), s.row_sum.data()};
  for (int y = 0; y < size.height;) {
    const Band band = BandFrom(y, bin, size.height);
    std::fill(s.distance.begin(), s.distance.end(), 0.0f);
    std::fill(s.moving.begin(), s.moving.end(), std::uint16_t{0});
    std::fill(s.row_sum.begin(), s.row_sum.end(), std::uint16_t{0});
    for (; y < band.end; ++y) {
      AccumulateDistanceRow(previous.ptr<std::uint8_t>(y), current.ptr<std::uint8_t>(y),
                            size.width, threshold_sq, static_cast<std::uint16_t>(y - band.begin),
                            columns);
    }
    s.bins.AddCounts(band.begin, s.moving.data(), s.row_sum.data());
    s.bins.AddValues(band.begin, s.distance.data());
  }
  return EstimateFromBins(s.bins, options, size);
}

}  // namespace detail

MovementEstimate LookForMovement(const cv::Mat& previous, const cv::Mat& current,
                                 const MovementOptions& options) {
  RequireFramePair(previous, current);
  options.Validate();
  thread_local detail::MovementScratch scratch;  // reused from call to call
  return detail::EstimateMovement(previous, current, options, scratch);
}

}  // namespace overwatch::vision
