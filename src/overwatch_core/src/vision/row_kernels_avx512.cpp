// The row kernels compiled for AVX-512 (F, BW, CD, DQ, VL: OpenCV's "AVX512_SKX" level), chosen
// at run time by row_kernels.cpp when the CPU has them. Only GCC on x86-64 builds this variant;
// elsewhere the file is empty. See row_kernels_avx2.cpp for how the instruction set is selected
// and why nothing compiled here shares a symbol with baseline code.
//
// OpenCV's AVX-512 VBMI byte shuffles are deliberately not enabled: with OpenCV 4.6 they did
// not reproduce the scalar reference (row_kernels_test would fail).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)

#define CV_CPU_DISPATCH_MODE AVX512_SKX
#define CV_SSE3 1
#define CV_SSSE3 1
#define CV_SSE4_1 1
#define CV_SSE4_2 1
#define CV_POPCNT 1
#define CV_AVX 1
#define CV_FMA3 1
#define CV_AVX2 1
#define CV_AVX_512F 1
#define CV_AVX_512BW 1
#define CV_AVX_512CD 1
#define CV_AVX_512DQ 1
#define CV_AVX_512VL 1
#define CV_AVX512_SKX 1

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <opencv2/core/cvdef.h>

#include "row_kernels.hpp"

#pragma GCC push_options
// GCC 12 warns inside its own avx512fintrin.h that the _mm512_undefined_* placeholders "may be
// used uninitialized" (GCC bug 105593, a false positive); -Werror would make it fatal.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC target( \
    "sse3,ssse3,sse4.1,sse4.2,popcnt,avx,fma,avx2,avx512f,avx512bw,avx512cd,avx512dq,avx512vl")
#include <immintrin.h>

#define OVERWATCH_SIMD_NS avx512
#include "row_kernels_simd.hpp"
#pragma GCC diagnostic pop
#pragma GCC pop_options

#endif
