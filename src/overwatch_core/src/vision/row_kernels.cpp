#include "row_kernels.hpp"

#include <cmath>

namespace overwatch::vision::detail {

// The instruction-set variants of the SIMD prefixes: row_kernels_baseline.cpp and
// row_kernels_avx2.cpp (the latter only where HasAvx2Variant()).
#define OVERWATCH_DECLARE_ROW_PREFIXES(ns)                                                    \
  namespace ns {                                                                              \
  int LabelRowPrefix(const std::uint8_t* rgb, std::uint8_t* labels, int width,                \
                     const ColorRules& rules);                                                \
  int AccumulateDistanceRowPrefix(const std::uint8_t* previous, const std::uint8_t* current,  \
                                  int width, std::int32_t threshold_sq,                       \
                                  std::uint16_t row_in_band, const DistanceColumns& out);     \
  }
OVERWATCH_DECLARE_ROW_PREFIXES(baseline)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define OVERWATCH_HAVE_AVX2_VARIANT 1
OVERWATCH_DECLARE_ROW_PREFIXES(avx2)
#else
#define OVERWATCH_HAVE_AVX2_VARIANT 0
#endif
#undef OVERWATCH_DECLARE_ROW_PREFIXES

namespace {

SimdLevel DetectSimdLevel() {
#if OVERWATCH_HAVE_AVX2_VARIANT
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kBaseline;
}

int LabelPrefix(const std::uint8_t* rgb, std::uint8_t* labels, int width,
                const ColorRules& rules, SimdLevel level) {
  switch (level) {
    case SimdLevel::kScalar: return 0;
    case SimdLevel::kBaseline: return baseline::LabelRowPrefix(rgb, labels, width, rules);
    case SimdLevel::kAvx2:
#if OVERWATCH_HAVE_AVX2_VARIANT
      return avx2::LabelRowPrefix(rgb, labels, width, rules);
#else
      return baseline::LabelRowPrefix(rgb, labels, width, rules);
#endif
  }
  return 0;
}

int DistancePrefix(const std::uint8_t* previous, const std::uint8_t* current, int width,
                   std::int32_t threshold_sq, std::uint16_t row_in_band,
                   const DistanceColumns& out, SimdLevel level) {
  switch (level) {
    case SimdLevel::kScalar: return 0;
    case SimdLevel::kBaseline:
      return baseline::AccumulateDistanceRowPrefix(previous, current, width, threshold_sq,
                                                   row_in_band, out);
    case SimdLevel::kAvx2:
#if OVERWATCH_HAVE_AVX2_VARIANT
      return avx2::AccumulateDistanceRowPrefix(previous, current, width, threshold_sq,
                                               row_in_band, out);
#else
      return baseline::AccumulateDistanceRowPrefix(previous, current, width, threshold_sq,
                                                   row_in_band, out);
#endif
  }
  return 0;
}

}  // namespace

std::string_view to_string(SimdLevel level) {
  switch (level) {
    case SimdLevel::kScalar: return "scalar";
    case SimdLevel::kBaseline: return "baseline";
    case SimdLevel::kAvx2: return "avx2";
  }
  return "invalid";
}

SimdLevel BestSimdLevel() {
  // The CPU does not change while the process runs; detect once.
  static const SimdLevel level = DetectSimdLevel();
  return level;
}

void LabelRow(const std::uint8_t* rgb, std::uint8_t* labels, int width, const ColorRules& rules,
              SimdLevel level) {
  for (int x = LabelPrefix(rgb, labels, width, rules, level); x < width; ++x) {
    const std::uint8_t* p = rgb + 3 * x;
    labels[x] = LabelOf(p[0], p[1], p[2], rules);
  }
}

void AccumulateDistanceRow(const std::uint8_t* previous, const std::uint8_t* current, int width,
                           std::int32_t threshold_sq, std::uint16_t row_in_band,
                           const DistanceColumns& out, SimdLevel level) {
  int x = DistancePrefix(previous, current, width, threshold_sq, row_in_band, out, level);
  for (; x < width; ++x) {
    const std::int32_t q = DistanceSq(previous + 3 * x, current + 3 * x);
    out.distance[x] += std::sqrt(static_cast<float>(q));
    if (q > threshold_sq) {
      out.moving[x] = static_cast<std::uint16_t>(out.moving[x] + 1);
      out.moving_row_sum[x] = static_cast<std::uint16_t>(out.moving_row_sum[x] + row_in_band);
    }
  }
}

}  // namespace overwatch::vision::detail
