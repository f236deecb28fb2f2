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

void MovementStream::Begin(cv::Size image, const MovementOptions& options) {
  image_ = image;
  bin_ = ScalePx(options.bin_px, image);
  bins_.Reset(image, cv::Size(bin_, bin_));
  const auto width = static_cast<std::size_t>(image.width);
  distance_.resize(width);
  moving_.resize(width);
  row_sum_.resize(width);
  // D > T  <=>  D^2 > T^2  <=>  D^2 > floor(T^2) for the integer D^2.
  threshold_sq_ =
      static_cast<std::int32_t>(std::floor(options.moving_distance * options.moving_distance));
  band_ = Band{};  // empty: the first row starts a band
}

void MovementStream::FoldBand() {
  bins_.AddCounts(band_.begin, moving_.data(), row_sum_.data());
  bins_.AddValues(band_.begin, distance_.data());
}

void MovementStream::AddRow(const std::uint8_t* previous, const std::uint8_t* current, int y) {
  if (y >= band_.end) {
    if (band_.end > band_.begin) FoldBand();
    band_ = BandFrom(y, bin_, image_.height);
    std::fill(distance_.begin(), distance_.end(), 0.0f);
    std::fill(moving_.begin(), moving_.end(), std::uint16_t{0});
    std::fill(row_sum_.begin(), row_sum_.end(), std::uint16_t{0});
  }
  const DistanceColumns columns{distance_.data(), moving_.data(), row_sum_.data()};
  AccumulateDistanceRow(previous, current, image_.width, threshold_sq_,
                        static_cast<std::uint16_t>(y - band_.begin), columns);
}

MovementEstimate MovementStream::End(const MovementOptions& options) {
  if (band_.end > band_.begin) FoldBand();
  band_ = Band{};
  return EstimateFromBins(bins_, options, image_);
}

MovementEstimate EstimateMovement(const cv::Mat& previous, const cv::Mat& current,
                                  const MovementOptions& options, MovementStream& stream) {
  stream.Begin(current.size(), options);
  for (int y = 0; y < current.rows; ++y) {
    stream.AddRow(previous.ptr<std::uint8_t>(y), current.ptr<std::uint8_t>(y), y);
  }
  return stream.End(options);
}

}  // namespace detail

MovementEstimate LookForMovement(const cv::Mat& previous, const cv::Mat& current,
                                 const MovementOptions& options) {
  RequireFramePair(previous, current);
  options.Validate();
  thread_local detail::MovementStream scratch;  // reused from call to call
  return detail::EstimateMovement(previous, current, options, scratch);
}

}  // namespace overwatch::vision
