#pragma once
// Internal: the universal-intrinsics bodies of the row kernels. Included only by
// row_kernels_baseline.cpp and row_kernels_avx2.cpp, each of which first selects the instruction
// set and defines OVERWATCH_SIMD_NS, the namespace that keeps the two builds' symbols apart.
// The functions process the longest SIMD-sized prefix of a row and return its length; the caller
// (row_kernels.cpp) finishes the row with the scalar reference.
#include <cstdint>

#include <opencv2/core/hal/intrin.hpp>

#include "row_kernels.hpp"

#ifndef OVERWATCH_SIMD_NS
#error "define OVERWATCH_SIMD_NS before including row_kernels_simd.hpp"
#endif

namespace overwatch::vision::detail::OVERWATCH_SIMD_NS {
#if CV_SIMD
namespace {

// Universal intrinsics that take no vector argument (so argument-dependent lookup cannot find
// them), and the vector types.
using cv::v_float32;
using cv::v_int16;
using cv::v_int32;
using cv::v_uint16;
using cv::v_uint8;
using cv::vx_load;
using cv::vx_setall_s16;
using cv::vx_setall_s32;
using cv::vx_setall_u16;
using cv::vx_setall_u8;
using cv::vx_setzero_s16;
using cv::vx_setzero_u8;

// ColorRules broadcast to vector registers (int16 lanes; see color_rules.hpp for the algebra).
struct SimdRules {
  explicit SimdRules(const ColorRules& k)
      : rb_smin(vx_setall_u16(static_cast<std::uint16_t>(k.red_blue.min_saturation))),
        y_smin(vx_setall_u16(static_cast<std::uint16_t>(k.yellow.min_saturation))),
        rb_vmin_1(vx_setall_s16(static_cast<std::int16_t>(k.red_blue.min_value - 1))),
        y_vmin_1(vx_setall_s16(static_cast<std::int16_t>(k.yellow.min_value - 1))),
        rb_cmin_1(vx_setall_s16(static_cast<std::int16_t>(k.red_blue.min_chroma - 1))),
        y_cmin_1(vx_setall_s16(static_cast<std::int16_t>(k.yellow.min_chroma - 1))),
        red_lo(vx_setall_s16(k.red_lo)), red_hi(vx_setall_s16(k.red_hi)),
        blue_lo(vx_setall_s16(k.blue_lo)), blue_hi(vx_setall_s16(k.blue_hi)),
        // yellow bounds 60 (G - R); the kernel tests 60 (R - G), so the bounds swap and negate.
        yellow_lo(vx_setall_s16(static_cast<std::int16_t>(-k.yellow_hi))),
        yellow_hi(vx_setall_s16(static_cast<std::int16_t>(-k.yellow_lo))) {}
  v_uint16 rb_smin, y_smin;
  v_int16 rb_vmin_1, y_vmin_1;  // floors minus one, for strict compares
  v_int16 rb_cmin_1, y_cmin_1;
  v_int16 red_lo, red_hi, blue_lo, blue_hi, yellow_lo, yellow_hi;
  v_int16 k60 = vx_setall_s16(60);
  v_uint16 k255 = vx_setall_u16(255);
  v_int16 red_bit = vx_setall_s16(kRedBit);
  v_int16 blue_bit = vx_setall_s16(kBlueBit);
  v_int16 yellow_bit = vx_setall_s16(kYellowBit);
};

// All-ones lanes where lo * c <= d60 <= hi * c.
inline v_int16 InHueRange(const v_int16& d60, const v_int16& c, const v_int16& lo,
                          const v_int16& hi) {
  return ~((v_mul_wrap(lo, c) > d60) | (d60 > v_mul_wrap(hi, c)));
}

// All-ones lanes where v >= min_value, c >= min_chroma and 255 c >= min_saturation v (the
// products reach 65025, so they are compared unsigned).
inline v_int16 IsValid(const v_int16& v, const v_int16& c, const v_uint16& smin,
                       const v_int16& vmin_1, const v_int16& cmin_1, const v_uint16& k255) {
  const v_uint16 lhs = v_mul_wrap(v_reinterpret_as_u16(c), k255);
  const v_uint16 rhs = v_mul_wrap(v_reinterpret_as_u16(v), smin);
  return v_reinterpret_as_s16(lhs >= rhs) & (v > vmin_1) & (c > cmin_1);
}

// Label bits for one int16 vector of pixels (channel values 0..255).
template <bool kSharedValidity>
inline v_int16 LabelLanes(const v_int16& r, const v_int16& g, const v_int16& b,
                          const SimdRules& k) {
  const v_int16 v = v_max(v_max(r, g), b);
  const v_int16 mn = v_min(v_min(r, g), b);
  const v_int16 c = v - mn;
  const v_int16 valid = IsValid(v, c, k.rb_smin, k.rb_vmin_1, k.rb_cmin_1, k.k255);
  const v_int16 rg60 = v_mul_wrap(r - g, k.k60);
  const v_int16 red = (r == v) & InHueRange(v_mul_wrap(g - b, k.k60), c, k.red_lo, k.red_hi);
  const v_int16 blue = (b == v) & InHueRange(rg60, c, k.blue_lo, k.blue_hi);
  const v_int16 yellow_valid =
      kSharedValidity ? valid : IsValid(v, c, k.y_smin, k.y_vmin_1, k.y_cmin_1, k.k255);
  const v_int16 yellow =
      (b == mn) & yellow_valid & InHueRange(rg60, c, k.yellow_lo, k.yellow_hi);
  return (((red & k.red_bit) | (blue & k.blue_bit)) & valid) | (yellow & k.yellow_bit);
}

// Adds one vector of labels to the sinks (see LabelSinks).
inline void AddToSinks(const v_uint8& label, int x, const LabelSinks& sinks) {
  if (sinks.yellow != nullptr) {
    const v_uint8 bit = vx_setall_u8(kYellowBit);
    v_int16 y0, y1;  // -1 where yellow
    v_expand(v_reinterpret_as_s8((label & bit) == bit), y0, y1);
    const int half = v_int16::nlanes;
    v_store(sinks.yellow + x,
            v_reinterpret_as_u16(v_reinterpret_as_s16(vx_load(sinks.yellow + x)) - y0));
    v_store(sinks.yellow + x + half,
            v_reinterpret_as_u16(v_reinterpret_as_s16(vx_load(sinks.yellow + x + half)) - y1));
  }
  if (sinks.red_blue != nullptr) {
    const v_uint8 red = label & vx_setall_u8(kRedBit);  // kRedBit == 1: +1 per red pixel
    const v_uint8 blue_bit = vx_setall_u8(kBlueBit);
    const v_uint8 blue = ((label & blue_bit) == blue_bit) & vx_setall_u8(16);
    v_store(sinks.red_blue + x, vx_load(sinks.red_blue + x) + red + blue);
  }
}

// Labels the SIMD-sized prefix of the row; returns how many pixels were done. Vectors whose
// pixels are all too dark or too grey for any class (V < min_value or C < min_chroma, tested on
// the 8-bit channels) skip the hue tests: their labels are 0 and the sinks are left unchanged.
template <bool kSharedValidity>
int LabelRowPrefixT(const std::uint8_t* rgb, std::uint8_t* labels, int width,
                    const ColorRules& rules, const LabelSinks& sinks) {
  static_assert(kRedBit == 1, "AddToSinks counts red with the bit itself");
  const SimdRules k(rules);
  const auto floor = [](std::int16_t a, std::int16_t b) {
    return static_cast<std::uint8_t>(a < b ? a : b);
  };
  const v_uint8 vmin = vx_setall_u8(floor(rules.red_blue.min_value, rules.yellow.min_value));
  const v_uint8 cmin = vx_setall_u8(floor(rules.red_blue.min_chroma, rules.yellow.min_chroma));
  constexpr int kLanes = v_uint8::nlanes;
  int x = 0;
  for (; x <= width - kLanes; x += kLanes) {
    v_uint8 r8, g8, b8;
    v_load_deinterleave(rgb + 3 * x, r8, g8, b8);
    const v_uint8 v8 = v_max(v_max(r8, g8), b8);
    const v_uint8 c8 = v8 - v_min(v_min(r8, g8), b8);
    if (!v_check_any((v8 >= vmin) & (c8 >= cmin))) {
      v_store(labels + x, vx_setzero_u8());
      continue;
    }
    v_uint16 r0, r1, g0, g1, b0, b1;
    v_expand(r8, r0, r1);
    v_expand(g8, g0, g1);
    v_expand(b8, b0, b1);
    const v_int16 l0 = LabelLanes<kSharedValidity>(
        v_reinterpret_as_s16(r0), v_reinterpret_as_s16(g0), v_reinterpret_as_s16(b0), k);
    const v_int16 l1 = LabelLanes<kSharedValidity>(
        v_reinterpret_as_s16(r1), v_reinterpret_as_s16(g1), v_reinterpret_as_s16(b1), k);
    const v_uint8 label = v_pack_u(l0, l1);
    v_store(labels + x, label);
    AddToSinks(label, x, sinks);
  }
  return x;
}

// Equation (1) for one int16 vector of channel differences: the squared distances of its
// pixels as two int32 vectors, in pixel order.
inline void DistanceSqLanes(const v_int16& dr, const v_int16& dg, const v_int16& db,
                            v_int32& q0, v_int32& q1) {
  v_int16 rg0, rg1, b0, b1;
  v_zip(dr, dg, rg0, rg1);
  v_zip(db, vx_setzero_s16(), b0, b1);
  q0 = v_dotprod(rg0, rg0, v_dotprod(b0, b0));
  q1 = v_dotprod(rg1, rg1, v_dotprod(b1, b1));
}

// Adds one int16 vector of pixels (starting at column x) to the column sums.
inline void AccumulateLanes(const v_int16& dr, const v_int16& dg, const v_int16& db, int x,
                            const v_int32& threshold_sq, const v_int16& row,
                            const DistanceColumns& out) {
  constexpr int kHalf = v_int32::nlanes;
  v_int32 q0, q1;
  DistanceSqLanes(dr, dg, db, q0, q1);
  v_store(out.distance + x, vx_load(out.distance + x) + v_sqrt(v_cvt_f32(q0)));
  v_store(out.distance + x + kHalf,
          vx_load(out.distance + x + kHalf) + v_sqrt(v_cvt_f32(q1)));
  // All-ones (-1) lanes where moving: subtracting counts them, AND-ing keeps the row offset.
  // Most vectors of a frame have no moving pixel and leave the counts as they are.
  const v_int32 moving0 = q0 > threshold_sq;
  const v_int32 moving1 = q1 > threshold_sq;
  if (!v_check_any(moving0 | moving1)) return;
  const v_int16 moving = v_pack(moving0, moving1);
  const v_int16 count = v_reinterpret_as_s16(vx_load(out.moving + x)) - moving;
  const v_int16 rows = v_reinterpret_as_s16(vx_load(out.moving_row_sum + x)) + (moving & row);
  v_store(out.moving + x, v_reinterpret_as_u16(count));
  v_store(out.moving_row_sum + x, v_reinterpret_as_u16(rows));
}

}  // namespace

int AccumulateDistanceRowPrefix(const std::uint8_t* previous, const std::uint8_t* current,
                                int width, std::int32_t threshold_sq, std::uint16_t row_in_band,
                                const DistanceColumns& out) {
  constexpr int kLanes = v_uint8::nlanes;
  const v_int32 t2 = vx_setall_s32(threshold_sq);
  const v_int16 row = vx_setall_s16(static_cast<std::int16_t>(row_in_band));
  int x = 0;
  // |previous - current| is taken per byte on the interleaved rows, so only the differences
  // are deinterleaved (one deinterleave per vector of pixels instead of one per frame). They
  // go through a stack buffer, stored and reloaded at the same offsets (store forwarding).
  alignas(64) std::uint8_t diff[3 * kLanes];
  for (; x <= width - kLanes; x += kLanes) {
    for (int k = 0; k < 3; ++k) {
      const int offset = 3 * x + k * kLanes;
      v_store_aligned(diff + k * kLanes,
                      v_absdiff(vx_load(previous + offset), vx_load(current + offset)));
    }
    v_uint8 dr, dg, db;
    v_load_deinterleave(diff, dr, dg, db);
    v_uint16 r0, r1, g0, g1, b0, b1;
    v_expand(dr, r0, r1);
    v_expand(dg, g0, g1);
    v_expand(db, b0, b1);
    AccumulateLanes(v_reinterpret_as_s16(r0), v_reinterpret_as_s16(g0),
                    v_reinterpret_as_s16(b0), x, t2, row, out);
    AccumulateLanes(v_reinterpret_as_s16(r1), v_reinterpret_as_s16(g1),
                    v_reinterpret_as_s16(b1), x + v_int16::nlanes, t2, row, out);
  }
  return x;
}

int LabelRowPrefix(const std::uint8_t* rgb, std::uint8_t* labels, int width,
                   const ColorRules& rules, const LabelSinks& sinks) {
  return rules.shared_validity() ? LabelRowPrefixT<true>(rgb, labels, width, rules, sinks)
                                 : LabelRowPrefixT<false>(rgb, labels, width, rules, sinks);
}

int CountCandidatesPrefix(const std::uint8_t* labels, const std::uint8_t* need, int width,
                          std::uint16_t row_in_band, std::uint16_t* count,
                          std::uint16_t* row_sum) {
  constexpr int kLanes = v_uint8::nlanes;
  constexpr int kHalf = v_int16::nlanes;
  const v_int16 row = vx_setall_s16(static_cast<std::int16_t>(row_in_band));
  const v_uint8 zero = vx_setzero_u8();
  int x = 0;
  for (; x <= width - kLanes; x += kLanes) {
    const v_uint8 hit = (vx_load(labels + x) & vx_load(need + x)) != zero;
    if (!v_check_any(hit)) continue;  // most of a frame: nothing to add
    v_int16 h0, h1;  // -1 where candidate
    v_expand(v_reinterpret_as_s8(hit), h0, h1);
    v_store(count + x, v_reinterpret_as_u16(v_reinterpret_as_s16(vx_load(count + x)) - h0));
    v_store(count + x + kHalf,
            v_reinterpret_as_u16(v_reinterpret_as_s16(vx_load(count + x + kHalf)) - h1));
    v_store(row_sum + x,
            v_reinterpret_as_u16(v_reinterpret_as_s16(vx_load(row_sum + x)) + (h0 & row)));
    v_store(row_sum + x + kHalf,
            v_reinterpret_as_u16(v_reinterpret_as_s16(vx_load(row_sum + x + kHalf)) + (h1 & row)));
  }
  return x;
}

#else  // no SIMD: the caller's scalar loop does the whole row

int LabelRowPrefix(const std::uint8_t*, std::uint8_t*, int, const ColorRules&,
                   const LabelSinks&) {
  return 0;
}
int CountCandidatesPrefix(const std::uint8_t*, const std::uint8_t*, int, std::uint16_t,
                          std::uint16_t*, std::uint16_t*) {
  return 0;
}
int AccumulateDistanceRowPrefix(const std::uint8_t*, const std::uint8_t*, int, std::int32_t,
                                std::uint16_t, const DistanceColumns&) {
  return 0;
}

#endif  // CV_SIMD
}  // namespace overwatch::vision::detail::OVERWATCH_SIMD_NS
