#pragma once
// Internal: which variant of the renderer's vector loops runs (render_shade::ShadeWalls,
// Scene::CastWallOver, render_pixels::WriteRow). Each takes the level as its last argument,
// defaulting to BestSimdLevel(), so that tests and benchmarks can run any level the CPU has on
// the same inputs (every level gives the same results, bit for bit; tested).
#include <cstdint>
#include <string_view>

// With GCC on x86-64 the AVX2 variants are compiled alongside (target pragma; the package is
// built for the x86-64 baseline, SSE2).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define OVERWATCH_SIM_AVX2_VARIANTS 1
#else
#define OVERWATCH_SIM_AVX2_VARIANTS 0
#endif

namespace overwatch::sim {

// kScalar: one element at a time (the reference); kBaseline: the compiler's baseline vectors
// (WriteRow's 16-byte pass; the others have none and run scalar); kAvx2: 4 doubles / 32 bytes
// per step. A CPU that runs a level runs the lower ones; a level the build lacks runs the next
// lower one it has.
enum class SimdLevel : std::uint8_t { kScalar, kBaseline, kAvx2 };
std::string_view to_string(SimdLevel level);

// The fastest level this CPU runs, detected once, or lower after LimitSimdLevel.
SimdLevel BestSimdLevel();
// For tests and benchmarks that compare levels in one process: from now on BestSimdLevel() is
// min(cap, the CPU's level). Returns the level now in force.
SimdLevel LimitSimdLevel(SimdLevel cap);

}  // namespace overwatch::sim
