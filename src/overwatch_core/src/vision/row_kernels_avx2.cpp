// The row kernels compiled for AVX2 + FMA, chosen at run time by row_kernels.cpp when the CPU
// has them (and not AVX-512, see row_kernels_avx512.cpp). Only GCC on x86-64 builds this variant; elsewhere the file is empty.
//
// OpenCV compiles its universal intrinsics at SSE2 width for code outside OpenCV itself. To get
// the 256-bit ones, this file does what OpenCV's own dispatched sources do: it declares the
// instruction set through the CV_* capability macros and CV_CPU_DISPATCH_MODE, which also puts
// the intrinsics in their own namespace (cv::hal_AVX2) so that nothing compiled here with AVX2
// shares a symbol with baseline code. The standard and OpenCV base headers are included before
// the target pragma, so their inline functions are compiled for the baseline only.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)

#define CV_CPU_DISPATCH_MODE AVX2
#define CV_SSE3 1
#define CV_SSSE3 1
#define CV_SSE4_1 1
#define CV_SSE4_2 1
#define CV_POPCNT 1
#define CV_AVX 1
#define CV_FMA3 1
#define CV_AVX2 1

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <opencv2/core/cvdef.h>

#include "row_kernels.hpp"

#pragma GCC push_options
#pragma GCC target("sse3,ssse3,sse4.1,sse4.2,popcnt,avx,fma,avx2")
#include <immintrin.h>

#define OVERWATCH_SIMD_NS avx2
#include "row_kernels_simd.hpp"
#pragma GCC pop_options

#endif
