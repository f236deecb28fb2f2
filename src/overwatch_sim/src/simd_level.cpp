#include "simd_level.hpp"

#include <algorithm>
#include <atomic>

namespace overwatch::sim {
namespace {

SimdLevel DetectCpuLevel() {
#if OVERWATCH_SIM_AVX2_VARIANTS
  __builtin_cpu_init();  // may run before libgcc's own constructor has
  if (__builtin_cpu_supports("avx2")) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kBaseline;
}

// The CPU does not change while the process runs: detect once (function-local statics: safe from
// other translation units' static initializers).
SimdLevel DetectedLevel() {
  static const SimdLevel level = DetectCpuLevel();
  return level;
}

std::atomic<SimdLevel>& CurrentLevel() {
  static std::atomic<SimdLevel> level{DetectedLevel()};
  return level;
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

SimdLevel BestSimdLevel() { return CurrentLevel().load(std::memory_order_relaxed); }

SimdLevel LimitSimdLevel(SimdLevel cap) {
  const SimdLevel level = std::min(cap, DetectedLevel());
  CurrentLevel().store(level, std::memory_order_relaxed);
  return level;
}

}  // namespace overwatch::sim
