#include "camera_renderer_shade.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "camera_renderer_pixels.hpp"

#if OVERWATCH_SIM_AVX2_VARIANTS
#include <immintrin.h>
#endif

namespace overwatch::sim::render_shade {
namespace {

// Columns [from, count), one at a time: the renderer's Incidence, DistanceShade, Rows and Shade.
void ShadeScalar(const Lighting& l, const Pinhole& p, double wall_height_m, const double* t,
                 const double* cos_x, const Eigen::Vector2d* dirs, const double* nx,
                 const double* ny, const double* base, int from, int count, int* rows,
                 std::uint8_t* rgb) {
  const double top_num = p.focal_px * (wall_height_m - p.mount_height_m);
  const double bottom_num = p.focal_px * (0.0 - p.mount_height_m);
  for (int x = from; x < count; ++x) {
    const double depth = t[x] * cos_x[x];
    const double dot = dirs[x].x() * nx[x] + dirs[x].y() * ny[x];
    const double incidence = 0.75 + 0.25 * std::abs(dot);
    const double shade = std::max(l.floor, 1.0 / (1.0 + l.per_m * depth));
    const double light = l.gain * incidence * shade;
    const double v_top = std::clamp(p.cy - top_num / depth, -p.limit, p.limit);
    const double v_bottom = std::clamp(p.cy - bottom_num / depth, -p.limit, p.limit);
    rows[2 * x] = std::max(0, render_pixels::CeilToInt(v_top - 0.5));
    rows[2 * x + 1] = std::min(p.height - 1, render_pixels::CeilToInt(v_bottom - 0.5) - 1);
    for (int c = 0; c < 3; ++c) {
      rgb[3 * x + c] = cv::saturate_cast<std::uint8_t>(base[3 * x + c] * light - l.noise_offset);
    }
  }
}

#if OVERWATCH_SIM_AVX2_VARIANTS
#pragma GCC push_options
#pragma GCC target("avx2")
// std::clamp(v, lo, hi): lo when v < lo, else hi when hi < v, else v.
inline __m256d Clamp(__m256d v, __m256d lo, __m256d hi) {
  const __m256d high = _mm256_blendv_pd(v, hi, _mm256_cmp_pd(hi, v, _CMP_LT_OQ));
  return _mm256_blendv_pd(high, lo, _mm256_cmp_pd(v, lo, _CMP_LT_OQ));
}

void ShadeAvx2(const Lighting& l, const Pinhole& p, double wall_height_m, const double* t,
               const double* cos_x, const Eigen::Vector2d* dirs, const double* nx,
               const double* ny, const double* base, int count, int* rows, std::uint8_t* rgb) {
  const __m256d top_num = _mm256_set1_pd(p.focal_px * (wall_height_m - p.mount_height_m));
  const __m256d bottom_num = _mm256_set1_pd(p.focal_px * (0.0 - p.mount_height_m));
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d three_quarters = _mm256_set1_pd(0.75);
  const __m256d quarter = _mm256_set1_pd(0.25);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256d floor = _mm256_set1_pd(l.floor);
  const __m256d per_m = _mm256_set1_pd(l.per_m);
  const __m256d gain = _mm256_set1_pd(l.gain);
  const __m256d offset = _mm256_set1_pd(l.noise_offset);
  const __m256d cy = _mm256_set1_pd(p.cy);
  const __m256d limit = _mm256_set1_pd(p.limit);
  const __m256d minus_limit = _mm256_set1_pd(-p.limit);
  const __m128i zero = _mm_setzero_si128();
  const __m128i last_row = _mm_set1_epi32(p.height - 1);
  const __m128i one_row = _mm_set1_epi32(1);
  const __m128i max_byte = _mm_set1_epi32(255);
  int x = 0;
  for (; x + 4 <= count; x += 4) {
    const __m256d depth = _mm256_mul_pd(_mm256_loadu_pd(t + x), _mm256_loadu_pd(cos_x + x));
    const double* d = dirs[x].data();  // x0 y0 x1 y1 x2 y2 x3 y3
    const __m256d d01 = _mm256_loadu_pd(d);
    const __m256d d23 = _mm256_loadu_pd(d + 4);
    const __m256d dx = _mm256_permute4x64_pd(_mm256_unpacklo_pd(d01, d23), 0xD8);
    const __m256d dy = _mm256_permute4x64_pd(_mm256_unpackhi_pd(d01, d23), 0xD8);
    const __m256d dot = _mm256_add_pd(_mm256_mul_pd(dx, _mm256_loadu_pd(nx + x)),
                                      _mm256_mul_pd(dy, _mm256_loadu_pd(ny + x)));
    const __m256d incidence =
        _mm256_add_pd(three_quarters, _mm256_mul_pd(quarter, _mm256_andnot_pd(sign, dot)));
    const __m256d inverse = _mm256_div_pd(one, _mm256_add_pd(one, _mm256_mul_pd(per_m, depth)));
    // std::max(floor, inverse): inverse when floor < inverse, else floor.
    const __m256d shade =
        _mm256_blendv_pd(floor, inverse, _mm256_cmp_pd(floor, inverse, _CMP_LT_OQ));
    const __m256d light = _mm256_mul_pd(_mm256_mul_pd(gain, incidence), shade);
    const __m256d v_top = Clamp(_mm256_sub_pd(cy, _mm256_div_pd(top_num, depth)), minus_limit,
                                limit);
    const __m256d v_bottom = Clamp(_mm256_sub_pd(cy, _mm256_div_pd(bottom_num, depth)),
                                   minus_limit, limit);
    // ceil of a value well inside the int range is exact, so its truncation is CeilToInt's.
    const __m128i y0 = _mm_max_epi32(
        zero, _mm256_cvttpd_epi32(_mm256_ceil_pd(_mm256_sub_pd(v_top, half))));
    const __m128i y1 = _mm_min_epi32(
        last_row,
        _mm_sub_epi32(_mm256_cvttpd_epi32(_mm256_ceil_pd(_mm256_sub_pd(v_bottom, half))),
                      one_row));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(rows + 2 * x), _mm_unpacklo_epi32(y0, y1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(rows + 2 * x + 4), _mm_unpackhi_epi32(y0, y1));
    // base is r g b per column: lanes of channel c are base[3 (x + k) + c].
    alignas(16) std::int32_t channel[3][4];
    for (int c = 0; c < 3; ++c) {
      const double* b = base + 3 * x + c;
      const __m256d v = _mm256_setr_pd(b[0], b[3], b[6], b[9]);
      // cvRound: the conversion rounds to nearest, ties to even (the default rounding mode);
      // then saturate_cast's clamp to [0, 255].
      const __m128i rounded = _mm256_cvtpd_epi32(_mm256_sub_pd(_mm256_mul_pd(v, light), offset));
      _mm_store_si128(reinterpret_cast<__m128i*>(channel[c]),
                      _mm_min_epi32(max_byte, _mm_max_epi32(zero, rounded)));
    }
    for (int k = 0; k < 4; ++k) {
      for (int c = 0; c < 3; ++c) {
        rgb[3 * (x + k) + c] = static_cast<std::uint8_t>(channel[c][k]);
      }
    }
  }
  ShadeScalar(l, p, wall_height_m, t, cos_x, dirs, nx, ny, base, x, count, rows, rgb);
}
#pragma GCC pop_options
#endif

}  // namespace

void ShadeWalls(const Lighting& lighting, const Pinhole& pinhole, double wall_height_m,
                const double* t, const double* cos_x, const Eigen::Vector2d* dirs,
                const double* nx, const double* ny, const double* base, int count, int* rows,
                std::uint8_t* rgb, SimdLevel level) {
#if OVERWATCH_SIM_AVX2_VARIANTS
  if (level >= SimdLevel::kAvx2) {
    ShadeAvx2(lighting, pinhole, wall_height_m, t, cos_x, dirs, nx, ny, base, count, rows, rgb);
    return;
  }
#endif
  (void)level;  // kScalar and kBaseline: no baseline vectors here
  ShadeScalar(lighting, pinhole, wall_height_m, t, cos_x, dirs, nx, ny, base, 0, count, rows,
              rgb);
}

}  // namespace overwatch::sim::render_shade
