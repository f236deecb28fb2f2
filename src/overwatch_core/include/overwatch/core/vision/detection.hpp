#pragma once
// Shared vocabulary of the perception functions.
#include <cstdint>
#include <string_view>

#include <opencv2/core.hpp>

namespace overwatch::vision {

// Outcome of a detection over one frame (the seed's FoundWayPoint / EnoughPixels vs
// NotEnoughPixels constants).
enum class DetectionStatus : std::uint8_t { kFound, kNotEnoughPixels };
std::string_view to_string(DetectionStatus s);

// The seed's tunables are given for its 320x240 camera. ScaleForImage returns how a length in
// pixels at the reference resolution maps to `size` (geometric mean of the x and y ratios).
inline constexpr int kReferenceWidthPx = 320;
inline constexpr int kReferenceHeightPx = 240;
double ScaleForImage(const cv::Size& size);
// Rounds reference_px * ScaleForImage(size) to an integer of at least 1.
int ScalePx(int reference_px, const cv::Size& size);
// A pixel count (an area) at the reference, scaled by ScaleForImage(size)^2, rounded, >= 1.
int ScaleCount(int reference_count, const cv::Size& size);

}  // namespace overwatch::vision
