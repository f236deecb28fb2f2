#include "overwatch/core/vision/detection.hpp"

#include <algorithm>
#include <cmath>

namespace overwatch::vision {

std::string_view to_string(DetectionStatus s) {
  switch (s) {
    case DetectionStatus::kFound: return "Found";
    case DetectionStatus::kNotEnoughPixels: return "NotEnoughPixels";
  }
  return "invalid";
}

double ScaleForImage(const cv::Size& size) {
  const double sx = static_cast<double>(size.width) / kReferenceWidthPx;
  const double sy = static_cast<double>(size.height) / kReferenceHeightPx;
  return std::sqrt(sx * sy);
}

int ScalePx(int reference_px, const cv::Size& size) {
  const long scaled = std::lround(reference_px * ScaleForImage(size));
  return static_cast<int>(std::max(1L, scaled));
}

int ScaleCount(int reference_count, const cv::Size& size) {
  const double scale = ScaleForImage(size);
  const long scaled = std::lround(reference_count * scale * scale);
  return static_cast<int>(std::max(1L, scaled));
}

}  // namespace overwatch::vision
