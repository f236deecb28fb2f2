// The row kernels at the compiler's baseline instruction set (SSE2 on x86-64, NEON on arm64).
#define OVERWATCH_SIMD_NS baseline
#include "row_kernels_simd.hpp"
