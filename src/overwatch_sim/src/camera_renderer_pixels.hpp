#pragma once
// Internal to camera_renderer.cpp: writing rows and columns of pixels, with the frame's noise
// added (saturating) as each pixel is written, and the small integer helpers of the row pass.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

namespace overwatch::sim::render_pixels {

inline std::uint8_t AddSat(std::uint8_t a, std::uint8_t b) {
  const int sum = a + b;
  return static_cast<std::uint8_t>(sum > 255 ? 255 : sum);
}

// One row of the frame, walls and background, with its noise:
//   out[i] = (mask[i] != 0 ? wall[i] : background[i % 3]) + noise[i], saturating, i < bytes,
// mask bytes 0 or 0xff (camera_renderer_noise.cpp: 32-byte vectors when the CPU has AVX2, else
// 16-byte ones; the same bytes either way).
void WriteRow(std::uint8_t* out, const cv::Vec3b& background, const std::uint8_t* wall,
              const std::uint8_t* mask, const std::uint8_t* noise, std::size_t bytes);

// Writes colour c (plus the noise at the same place, when there is noise) to one pixel.
inline void PutPixel(std::uint8_t* p, const std::uint8_t* noise, const cv::Vec3b& c) {
  if (noise == nullptr) {
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  } else {
    p[0] = AddSat(c[0], noise[0]);
    p[1] = AddSat(c[1], noise[1]);
    p[2] = AddSat(c[2], noise[2]);
  }
}

// static_cast<int>(std::ceil(v)) for v well inside the int range, without the libm call.
inline int CeilToInt(double v) {
  const int t = static_cast<int>(v);  // truncates toward zero
  return static_cast<double>(t) < v ? t + 1 : t;
}

// Rows y0..y1 of column x in colour c, plus the noise (null: none) at the same place.
inline void FillColumn(cv::Mat& rgb, const std::uint8_t* noise, std::size_t noise_step, int x,
                       int y0, int y1, const cv::Vec3b& c) {
  if (y1 < y0) return;
  const std::size_t step = rgb.step[0];
  std::uint8_t* p = rgb.ptr<std::uint8_t>(y0) + 3 * static_cast<std::size_t>(x);
  const std::uint8_t* n =
      noise == nullptr ? nullptr : noise + y0 * noise_step + 3 * static_cast<std::size_t>(x);
  for (int y = y0; y <= y1; ++y, p += step) {
    PutPixel(p, n, c);
    if (n != nullptr) n += noise_step;
  }
}

// Sorts the columns with a non-empty [key_lo, ...] into buckets by row (counting sort):
// bucket y is order[at[y], at[y + 1]).
template <typename Key>
void BucketByRow(int columns, int rows, Key key, std::vector<int>& at, std::vector<int>& order) {
  at.assign(static_cast<std::size_t>(rows) + 2, 0);
  for (int x = 0; x < columns; ++x) {
    const int y = key(x);
    if (y >= 0 && y < rows) ++at[static_cast<std::size_t>(y) + 2];
  }
  for (int y = 0; y < rows; ++y) at[static_cast<std::size_t>(y) + 2] += at[static_cast<std::size_t>(y) + 1];
  order.resize(static_cast<std::size_t>(at[static_cast<std::size_t>(rows) + 1]));
  for (int x = 0; x < columns; ++x) {
    const int y = key(x);
    if (y >= 0 && y < rows) order[static_cast<std::size_t>(at[static_cast<std::size_t>(y) + 1]++)] = x;
  }
}

}  // namespace overwatch::sim::render_pixels
