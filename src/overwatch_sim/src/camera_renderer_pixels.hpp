#pragma once
// Internal to camera_renderer.cpp: writing runs and columns of pixels, with the frame's noise
// added (saturating) as each pixel is written, and the small integer helpers of the row pass.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

namespace overwatch::sim::render_pixels {

// Fills runs of pixels with one colour, 16 pixels (three 16-byte vectors) per step. The
// pattern is built once per colour: a row's background has many gaps between walls.
class PixelFiller {
 public:
  explicit PixelFiller(const cv::Vec3b& c) {
    for (int i = 0; i < 48; i += 3) {
      pattern_[i] = c[0];
      pattern_[i + 1] = c[1];
      pattern_[i + 2] = c[2];
    }
  }
  void Fill(std::uint8_t* p, int count) const {
    if (count <= 0) return;
    const std::size_t total = static_cast<std::size_t>(count) * 3;
    std::size_t done = 0;
#if CV_SIMD128
    const cv::v_uint8x16 a = cv::v_load_aligned(pattern_);
    const cv::v_uint8x16 b = cv::v_load_aligned(pattern_ + 16);
    const cv::v_uint8x16 d = cv::v_load_aligned(pattern_ + 32);
    for (; done + 48 <= total; done += 48) {
      cv::v_store(p + done, a);
      cv::v_store(p + done + 16, b);
      cv::v_store(p + done + 32, d);
    }
#endif
    for (std::size_t i = 0; done < total; ++done, ++i) p[done] = pattern_[i];
  }
  // The same with noise[i] added to every byte, saturating (noise: as many bytes as p).
  void FillNoisy(std::uint8_t* p, const std::uint8_t* noise, int count) const {
    if (count <= 0) return;
    const std::size_t total = static_cast<std::size_t>(count) * 3;
    std::size_t done = 0;
#if CV_SIMD128
    const cv::v_uint8x16 a = cv::v_load_aligned(pattern_);
    const cv::v_uint8x16 b = cv::v_load_aligned(pattern_ + 16);
    const cv::v_uint8x16 d = cv::v_load_aligned(pattern_ + 32);
    for (; done + 48 <= total; done += 48) {  // v_uint8x16 + saturates
      cv::v_store(p + done, a + cv::v_load(noise + done));
      cv::v_store(p + done + 16, b + cv::v_load(noise + done + 16));
      cv::v_store(p + done + 32, d + cv::v_load(noise + done + 32));
    }
#endif
    for (std::size_t i = 0; done < total; ++done, ++i) p[done] = AddSat(pattern_[i], noise[done]);
  }

  static std::uint8_t AddSat(std::uint8_t a, std::uint8_t b) {
    const int sum = a + b;
    return static_cast<std::uint8_t>(sum > 255 ? 255 : sum);
  }

 private:
  alignas(16) std::uint8_t pattern_[48];
};

// out[i] = src[i] + noise[i], saturating, for `bytes` bytes.
inline void AddNoisy(std::uint8_t* out, const std::uint8_t* src, const std::uint8_t* noise,
              std::size_t bytes) {
  std::size_t i = 0;
#if CV_SIMD128
  for (; i + 16 <= bytes; i += 16) cv::v_store(out + i, cv::v_load(src + i) + cv::v_load(noise + i));
#endif
  for (; i < bytes; ++i) out[i] = PixelFiller::AddSat(src[i], noise[i]);
}

// Writes colour c (plus the noise at the same place, when there is noise) to one pixel.
inline void PutPixel(std::uint8_t* p, const std::uint8_t* noise, const cv::Vec3b& c) {
  if (noise == nullptr) {
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  } else {
    p[0] = PixelFiller::AddSat(c[0], noise[0]);
    p[1] = PixelFiller::AddSat(c[1], noise[1]);
    p[2] = PixelFiller::AddSat(c[2], noise[2]);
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

// The first column >= from (and < n) whose bit in `words` is `set`, or n.
inline int NextColumn(const std::vector<std::uint64_t>& words, int from, int n, bool set) {
  if (from >= n) return n;
  std::size_t i = static_cast<std::size_t>(from) >> 6;
  std::uint64_t word = (set ? words[i] : ~words[i]) & (~0ull << (from & 63));
  while (word == 0) {
    if (++i >= words.size()) return n;
    word = set ? words[i] : ~words[i];
  }
  return std::min(n, static_cast<int>(i * 64) + __builtin_ctzll(word));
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
