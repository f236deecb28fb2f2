#pragma once
// Internal: the per-row kernels that every perception function is built on. They use OpenCV's
// universal intrinsics, dispatched at run time by instruction set (SimdLevel), and finish each
// row (or, without SIMD, do all of it) with the scalar reference.
#include <cstdint>
#include <string_view>

#include "color_rules.hpp"

namespace overwatch::vision::detail {

// Which implementation runs: kScalar is the reference loop, kBaseline the universal intrinsics
// at the compiler's baseline (SSE2 / NEON), kAvx2 and kAvx512 the same code at 256 and 512 bits
// (x86-64 with GCC). Every level gives bit-identical results; a CPU that runs a level runs all
// the lower ones.
enum class SimdLevel : std::uint8_t { kScalar, kBaseline, kAvx2, kAvx512 };
std::string_view to_string(SimdLevel level);
// The fastest level this CPU runs (kAvx2: AVX2 + FMA; kAvx512: also AVX-512 F/BW/CD/DQ/VL),
// detected once, or lower after LimitSimdLevel.
SimdLevel BestSimdLevel();
// For benchmarks and tests that compare levels in one process: from now on BestSimdLevel() is
// min(cap, the CPU's level). Returns the level now in force.
SimdLevel LimitSimdLevel(SimdLevel cap);

// Per-column counts a LabelRow call adds to (arrays of length >= width; null: not wanted).
struct LabelSinks {
  std::uint16_t* yellow = nullptr;   // += 1 where the label has kYellowBit
  std::uint8_t* red_blue = nullptr;  // += 1 where kRedBit, += 16 where kBlueBit (packed nibbles)
};

// Writes LabelOf(pixel) for `width` RGB pixels (3 * width bytes at rgb) into labels[0, width)
// and adds the pixels to `sinks`.
void LabelRow(const std::uint8_t* rgb, std::uint8_t* labels, int width, const ColorRules& rules,
              const LabelSinks& sinks = {}, SimdLevel level = BestSimdLevel());

// Candidate pixels are those with (labels[x] & need[x]) != 0: count[x] += 1 and
// row_sum[x] += row_in_band for each.
void CountCandidatesRow(const std::uint8_t* labels, const std::uint8_t* need, int width,
                        std::uint16_t row_in_band, std::uint16_t* count, std::uint16_t* row_sum,
                        SimdLevel level = BestSimdLevel());

// Per-column sums over the rows of a band, one slot per image column (each of length >= width).
// Non-owning; the caller keeps the arrays alive and zeroes them when a band starts.
struct DistanceColumns {
  float* distance = nullptr;               // += D, the equation (1) colour distance
  std::uint16_t* moving = nullptr;         // += 1 where D^2 > threshold_sq
  std::uint16_t* moving_row_sum = nullptr; // += row_in_band where D^2 > threshold_sq
};

// The squared distance of equation (1) between two RGB pixels.
inline std::int32_t DistanceSq(const std::uint8_t* p, const std::uint8_t* c) {
  const int dr = p[0] - c[0], dg = p[1] - c[1], db = p[2] - c[2];
  return dr * dr + dg * dg + db * db;
}

// Adds one row of equation (1) between `previous` and `current` (3 * width bytes each) to `out`.
// D is sqrt(float(D^2)), correctly rounded, so every level's sums agree exactly per column.
// Precondition: each column's sums stay below 65536 (the caller folds bands often enough).
void AccumulateDistanceRow(const std::uint8_t* previous, const std::uint8_t* current, int width,
                           std::int32_t threshold_sq, std::uint16_t row_in_band,
                           const DistanceColumns& out, SimdLevel level = BestSimdLevel());

}  // namespace overwatch::vision::detail
