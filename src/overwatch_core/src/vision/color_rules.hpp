#pragma once
// Internal: ColorOptions in the integer form shared by the scalar and SIMD classifiers.
//
// With V = max(R,G,B), C = V - min(R,G,B) and the hue h in degrees, ColorOptions reads as
//   valid  : V >= min_value, C >= min_chroma and 255 C >= min_saturation V  (S = 255 C / V)
//   red    : max is R and 2*red_hue_min_wrap - 360 <= h <= 2*red_hue_max, h = 60 (G - B) / C
//   blue   : max is B and 2*blue_hue_min <= h <= 2*blue_hue_max,   h = 240 + 60 (R - G) / C
//   yellow : min is B and 2*yellow_hue_min <= h <= 2*yellow_hue_max, h = 60 + 60 (G - R) / C
// Multiplying through by C gives exact integer tests whose terms all fit in int16
// (|60 * difference| <= 15300, |multiplier * C| <= 60 * 255), which is what the SIMD code uses.
//
// This header is included by the SIMD translation units compiled for other instruction sets, so
// it must stay free of OpenCV and standard-library function templates (see row_kernels_simd.hpp).
#include <cstdint>

namespace cv {
class Mat;
}
namespace overwatch::vision {
struct ColorOptions;
}

namespace overwatch::vision::detail {

// Bits of a label image (CV_8UC1). Yellow is independent of the others. Red and blue never
// both hold: that needs R == B == V, i.e. a red hue of -60 degrees, outside Validate()'s range.
inline constexpr std::uint8_t kRedBit = 1;
inline constexpr std::uint8_t kBlueBit = 2;
inline constexpr std::uint8_t kYellowBit = 4;

// The "coloured at all" floors. Validate() guarantees min_saturation >= 1 and min_value >= 1,
// hence C >= 1 for every valid pixel (the hue tests divide by C).
struct Validity {
  std::int16_t min_saturation = 1;  // S floor, 1..255
  std::int16_t min_value = 1;       // V floor, 1..255
  std::int16_t min_chroma = 0;      // C floor, 0..255
  bool operator==(const Validity& o) const {
    return min_saturation == o.min_saturation && min_value == o.min_value &&
           min_chroma == o.min_chroma;
  }
};

// Each [lo, hi] pair bounds 60 * difference / C, i.e. the hue relative to its sextant formula.
struct ColorRules {
  Validity red_blue;             // floors used by the red and blue tests
  Validity yellow;               // floors used by the yellow test
  std::int16_t red_lo = 0, red_hi = 0;        // against 60 (G - B)
  std::int16_t blue_lo = 0, blue_hi = 0;      // against 60 (R - G)
  std::int16_t yellow_lo = 0, yellow_hi = 0;  // against 60 (G - R)
  bool shared_validity() const { return red_blue == yellow; }
};

// Red and blue come from `red_blue`, yellow from `yellow`. Both must have passed Validate().
ColorRules MakeColorRules(const ColorOptions& red_blue, const ColorOptions& yellow);

// Throws std::invalid_argument("<what>: expected ...") unless rgb is a non-empty CV_8UC3 image.
void RequireRgbImage(const cv::Mat& rgb, const char* what);

// (Re)allocates labels as CV_8UC1 of rgb's size and fills it with LabelOf of every pixel.
void LabelImage(const cv::Mat& rgb, const ColorRules& rules, cv::Mat& labels);

inline bool IsValid(int v, int c, const Validity& f) {
  return v >= f.min_value && c >= f.min_chroma && 255 * c >= f.min_saturation * v;
}

inline bool InHueRange(int difference, int c, int lo, int hi) {
  const int d60 = 60 * difference;
  return lo * c <= d60 && d60 <= hi * c;
}

// The scalar reference classifier; the SIMD row kernel must agree with it bit for bit.
inline std::uint8_t LabelOf(int r, int g, int b, const ColorRules& k) {
  const int v = r > g ? (r > b ? r : b) : (g > b ? g : b);
  const int mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
  const int c = v - mn;
  std::uint8_t label = 0;
  if (IsValid(v, c, k.red_blue)) {
    if (r == v && InHueRange(g - b, c, k.red_lo, k.red_hi)) label |= kRedBit;
    if (b == v && InHueRange(r - g, c, k.blue_lo, k.blue_hi)) label |= kBlueBit;
  }
  if (b == mn && IsValid(v, c, k.yellow) && InHueRange(g - r, c, k.yellow_lo, k.yellow_hi)) {
    label |= kYellowBit;
  }
  return label;
}

}  // namespace overwatch::vision::detail
