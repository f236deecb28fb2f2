// WriteRow of camera_renderer_pixels.hpp: the one per-pixel pass of every rendered row. The sim
// package is built for the x86-64 baseline (SSE2); where simd_level.hpp says so an AVX2 variant
// is compiled alongside (target pragma), run at SimdLevel kAvx2 (the default when the CPU has it).
// Selecting and saturating byte addition are exact, so every variant writes the same bytes.
#include <array>
#include <cstddef>
#include <cstdint>

#include "camera_renderer_pixels.hpp"

#if OVERWATCH_SIM_AVX2_VARIANTS
#include <immintrin.h>
#endif

namespace overwatch::sim::render_pixels {
namespace {

// Bytes [from, bytes) of the row, one at a time.
void WriteRowScalar(std::uint8_t* out, const cv::Vec3b& background, const std::uint8_t* wall,
                    const std::uint8_t* mask, const std::uint8_t* noise, std::size_t from,
                    std::size_t bytes) {
  for (std::size_t i = from; i < bytes; ++i) {
    out[i] = AddSat(mask[i] != 0 ? wall[i] : background[static_cast<int>(i % 3)], noise[i]);
  }
}

void WriteRowBaseline(std::uint8_t* out, const cv::Vec3b& background, const std::uint8_t* wall,
                      const std::uint8_t* mask, const std::uint8_t* noise, std::size_t bytes) {
  std::size_t i = 0;
#if CV_SIMD128
  alignas(16) std::uint8_t pattern[48];  // the background, 16 pixels
  for (int k = 0; k < 48; ++k) pattern[k] = background[k % 3];
  const cv::v_uint8x16 p[3] = {cv::v_load_aligned(pattern), cv::v_load_aligned(pattern + 16),
                               cv::v_load_aligned(pattern + 32)};
  for (; i + 48 <= bytes; i += 48) {
    for (std::size_t k = 0; k < 3; ++k) {  // v_uint8x16 + saturates
      const std::size_t at = i + 16 * k;
      cv::v_store(out + at, cv::v_select(cv::v_load(mask + at), cv::v_load(wall + at), p[k]) +
                                cv::v_load(noise + at));
    }
  }
#endif
  WriteRowScalar(out, background, wall, mask, noise, i, bytes);
}

#if OVERWATCH_SIM_AVX2_VARIANTS
constexpr std::array<std::uint8_t, 96> ChannelOfByte() {
  std::array<std::uint8_t, 96> c{};
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = static_cast<std::uint8_t>(k % 3);
  return c;
}
constexpr std::array<std::uint8_t, 96> kChannelOfByte = ChannelOfByte();

#pragma GCC push_options
#pragma GCC target("avx2")
// out[at, at + 32) from pattern (the background bytes there), the wall, its mask and the noise.
inline void WriteBlock(std::uint8_t* out, const std::uint8_t* wall, const std::uint8_t* mask,
                       const std::uint8_t* noise, std::size_t at, const __m256i& pattern) {
  const __m256i w = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(wall + at));
  const __m256i m = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(mask + at));
  const __m256i n = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(noise + at));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + at),
                      _mm256_adds_epu8(_mm256_blendv_epi8(pattern, w, m), n));
}

void WriteRowAvx2(std::uint8_t* out, const cv::Vec3b& background, const std::uint8_t* wall,
                  const std::uint8_t* mask, const std::uint8_t* noise, std::size_t bytes) {
  // The background, 32 pixels in three vectors: r, g, b in bytes 0-2 of every 32-bit group,
  // shuffled (within each 128-bit lane) by the channel of each byte.
  const __m256i rgb0 = _mm256_set1_epi32(static_cast<int>(
      background[0] | (background[1] << 8) | (background[2] << 16)));
  const auto* channel = reinterpret_cast<const __m256i*>(kChannelOfByte.data());
  const __m256i p[3] = {_mm256_shuffle_epi8(rgb0, _mm256_loadu_si256(channel)),
                        _mm256_shuffle_epi8(rgb0, _mm256_loadu_si256(channel + 1)),
                        _mm256_shuffle_epi8(rgb0, _mm256_loadu_si256(channel + 2))};
  std::size_t i = 0;
  for (; i + 96 <= bytes; i += 96) {
    WriteBlock(out, wall, mask, noise, i, p[0]);
    WriteBlock(out, wall, mask, noise, i + 32, p[1]);
    WriteBlock(out, wall, mask, noise, i + 64, p[2]);
  }
  for (std::size_t k = 0; i + 32 <= bytes; i += 32, ++k) {  // k < 2
    WriteBlock(out, wall, mask, noise, i, p[k]);
  }
  WriteRowScalar(out, background, wall, mask, noise, i, bytes);
}
#pragma GCC pop_options
#endif

}  // namespace

void WriteRow(std::uint8_t* out, const cv::Vec3b& background, const std::uint8_t* wall,
              const std::uint8_t* mask, const std::uint8_t* noise, std::size_t bytes,
              SimdLevel level) {
  switch (level) {
    case SimdLevel::kScalar: WriteRowScalar(out, background, wall, mask, noise, 0, bytes); return;
    case SimdLevel::kBaseline: break;
    case SimdLevel::kAvx2:
#if OVERWATCH_SIM_AVX2_VARIANTS
      WriteRowAvx2(out, background, wall, mask, noise, bytes);
      return;
#else
      break;
#endif
  }
  WriteRowBaseline(out, background, wall, mask, noise, bytes);
}

}  // namespace overwatch::sim::render_pixels
