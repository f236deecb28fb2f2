#pragma once
// Internal to camera_renderer.cpp: writing the frame's rows, with its noise added (saturating)
// as each pixel is written, and the small helpers of the pixel arithmetic.
#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

#include "simd_level.hpp"

namespace overwatch::sim::render_pixels {

inline std::uint8_t AddSat(std::uint8_t a, std::uint8_t b) {
  const int sum = a + b;
  return static_cast<std::uint8_t>(sum > 255 ? 255 : sum);
}

// static_cast<int>(std::ceil(v)) for v well inside the int range, without the libm call.
inline int CeilToInt(double v) {
  const int t = static_cast<int>(v);  // truncates toward zero
  return static_cast<double>(t) < v ? t + 1 : t;
}

// One row of the frame, with its noise (colour: what covers each column, where mask says so):
//   out[i] = (mask[i] != 0 ? colour[i] : background[i % 3]) + noise[i], saturating, i < bytes,
// mask bytes 0 or 0xff (camera_renderer_noise.cpp: 32-byte vectors at SimdLevel kAvx2, 16-byte
// ones at kBaseline, one byte at a time at kScalar; the same bytes at every level).
void WriteRow(std::uint8_t* out, const cv::Vec3b& background, const std::uint8_t* colour,
              const std::uint8_t* mask, const std::uint8_t* noise, std::size_t bytes,
              SimdLevel level = BestSimdLevel());

}  // namespace overwatch::sim::render_pixels
