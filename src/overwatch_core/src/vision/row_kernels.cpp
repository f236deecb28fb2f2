#include "row_kernels.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace overwatch::vision::detail {

// The instruction-set variants of the SIMD prefixes: row_kernels_baseline.cpp,
// row_kernels_avx2.cpp and row_kernels_avx512.cpp (the last two with GCC on x86-64 only).
#define OVERWATCH_DECLARE_ROW_PREFIXES(ns)                                                    \
  namespace ns {                                                                              \
  int LabelRowPrefix(const std::uint8_t* rgb, std::uint8_t* labels, int width,                \
                     const ColorRules& rules, const LabelSinks& sinks);                       \
  int CountCandidatesPrefix(const std::uint8_t* labels, const std::uint8_t* need, int width,   \
                            std::uint16_t row_in_band, std::uint16_t* count,                  \
                            std::uint16_t* row_sum);                                          \
  int AccumulateDistanceRowPrefix(const std::uint8_t* previous, const std::uint8_t* current,  \
                                  int width, std::int32_t threshold_sq,                       \
                                  std::uint16_t row_in_band, const DistanceColumns& out);     \
  }
OVERWATCH_DECLARE_ROW_PREFIXES(baseline)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define OVERWATCH_HAVE_AVX2_VARIANT 1
OVERWATCH_DECLARE_ROW_PREFIXES(avx2)
OVERWATCH_DECLARE_ROW_PREFIXES(avx512)
#else
#define OVERWATCH_HAVE_AVX2_VARIANT 0
#endif
#undef OVERWATCH_DECLARE_ROW_PREFIXES

namespace {

SimdLevel DetectCpuLevel() {
#if OVERWATCH_HAVE_AVX2_VARIANT
  __builtin_cpu_init();  // may run before libgcc's own constructor has
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") &&
                      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") &&
                      __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  if (avx512) return SimdLevel::kAvx512;
  if (avx2) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kBaseline;
}

SimdLevel DetectSimdLevel() {
#ifdef OVERWATCH_VISION_MAX_SIMD
  // Build-time cap, to measure a lower level on a CPU that has higher ones:
  // -DOVERWATCH_VISION_MAX_SIMD=0 (scalar), 1 (baseline), 2 (avx2) or 3 (avx512).
  constexpr auto kCap = static_cast<SimdLevel>(OVERWATCH_VISION_MAX_SIMD);
  static_assert(kCap <= SimdLevel::kAvx512, "OVERWATCH_VISION_MAX_SIMD must be 0..3");
#else
  constexpr SimdLevel kCap = SimdLevel::kAvx512;
#endif
  return std::min(DetectCpuLevel(), kCap);
}


// Calls ns::fn(args...) for the namespace of `level` (0 for kScalar: no SIMD prefix).
// (A level the build lacks falls back to the next lower one it has.)
#if OVERWATCH_HAVE_AVX2_VARIANT
#define OVERWATCH_DISPATCH(level, fn, ...)                                 \
  ((level) == SimdLevel::kScalar     ? 0                                   \
   : (level) == SimdLevel::kBaseline ? baseline::fn(__VA_ARGS__)           \
   : (level) == SimdLevel::kAvx2     ? avx2::fn(__VA_ARGS__)               \
                                     : avx512::fn(__VA_ARGS__))
#else
#define OVERWATCH_DISPATCH(level, fn, ...) \
  ((level) == SimdLevel::kScalar ? 0 : baseline::fn(__VA_ARGS__))
#endif

int LabelPrefix(const std::uint8_t* rgb, std::uint8_t* labels, int width,
                const ColorRules& rules, const LabelSinks& sinks, SimdLevel level) {
  return OVERWATCH_DISPATCH(level, LabelRowPrefix, rgb, labels, width, rules, sinks);
}

int DistancePrefix(const std::uint8_t* previous, const std::uint8_t* current, int width,
                   std::int32_t threshold_sq, std::uint16_t row_in_band,
                   const DistanceColumns& out, SimdLevel level) {
  return OVERWATCH_DISPATCH(level, AccumulateDistanceRowPrefix, previous, current, width,
                            threshold_sq, row_in_band, out);
}

int CandidatesPrefix(const std::uint8_t* labels, const std::uint8_t* need, int width,
                     std::uint16_t row_in_band, std::uint16_t* count, std::uint16_t* row_sum,
                     SimdLevel level) {
  return OVERWATCH_DISPATCH(level, CountCandidatesPrefix, labels, need, width, row_in_band, count,
                            row_sum);
}

#undef OVERWATCH_DISPATCH

}  // namespace

std::string_view to_string(SimdLevel level) {
  switch (level) {
    case SimdLevel::kScalar: return "scalar";
    case SimdLevel::kBaseline: return "baseline";
    case SimdLevel::kAvx2: return "avx2";
    case SimdLevel::kAvx512: return "avx512";
  }
  return "invalid";
}

namespace {
// The CPU does not change while the process runs; detect once (function-local statics: safe
// from other translation units' static initializers).
SimdLevel DetectedLevel() {
  static const SimdLevel level = DetectSimdLevel();
  return level;
}
std::atomic<SimdLevel>& CurrentLevel() {
  static std::atomic<SimdLevel> level{DetectedLevel()};
  return level;
}
}  // namespace

SimdLevel BestSimdLevel() { return CurrentLevel().load(std::memory_order_relaxed); }

SimdLevel LimitSimdLevel(SimdLevel cap) {
  const SimdLevel level = std::min(cap, DetectedLevel());
  CurrentLevel().store(level, std::memory_order_relaxed);
  return level;
}

void LabelRow(const std::uint8_t* rgb, std::uint8_t* labels, int width, const ColorRules& rules,
              const LabelSinks& sinks, SimdLevel level) {
  for (int x = LabelPrefix(rgb, labels, width, rules, sinks, level); x < width; ++x) {
    const std::uint8_t* p = rgb + 3 * x;
    const std::uint8_t label = LabelOf(p[0], p[1], p[2], rules);
    labels[x] = label;
    if (sinks.yellow != nullptr && (label & kYellowBit)) ++sinks.yellow[x];
    if (sinks.red_blue != nullptr) {
      sinks.red_blue[x] = static_cast<std::uint8_t>(sinks.red_blue[x] + (label & kRedBit) +
                                                    ((label & kBlueBit) ? 16 : 0));
    }
  }
}

void CountCandidatesRow(const std::uint8_t* labels, const std::uint8_t* need, int width,
                        std::uint16_t row_in_band, std::uint16_t* count, std::uint16_t* row_sum,
                        SimdLevel level) {
  int x = CandidatesPrefix(labels, need, width, row_in_band, count, row_sum, level);
  for (; x < width; ++x) {
    if ((labels[x] & need[x]) == 0) continue;
    ++count[x];
    row_sum[x] = static_cast<std::uint16_t>(row_sum[x] + row_in_band);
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
