#include "overwatch/core/vision/color.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "color_rules.hpp"
#include "overwatch/util/require.hpp"
#include "row_kernels.hpp"

namespace overwatch::vision {
namespace {

void RequireRange(int value, int lo, int hi, const char* field) {
  util::RequireInRange(std::string("ColorOptions.") + field, value, util::Range::Closed(lo, hi));
}

void RequireOrdered(int lo, int hi, const char* lo_field, const char* hi_field) {
  if (lo > hi) {
    throw std::invalid_argument(std::string("ColorOptions.") + lo_field + " = " +
                                std::to_string(lo) + ": must be <= " + hi_field + " = " +
                                std::to_string(hi));
  }
}

// out[x] = 255 where (labels[x] & bit) != 0, else 0 (a loop the compiler vectorises).
void SplitBit(const std::uint8_t* labels, int width, int shift, std::uint8_t* out) {
  for (int x = 0; x < width; ++x) {
    out[x] = static_cast<std::uint8_t>(0u - ((labels[x] >> shift) & 1u));
  }
}

}  // namespace

std::string_view to_string(PixelColor c) {
  switch (c) {
    case PixelColor::kNeutral: return "NEUTRAL";
    case PixelColor::kRed: return "RED";
    case PixelColor::kBlue: return "BLUE";
    case PixelColor::kYellow: return "YELLOW";
  }
  return "invalid";
}

void ColorOptions::Validate() const {
  RequireRange(min_saturation, 1, 255, "min_saturation");
  RequireRange(min_value, 1, 255, "min_value");
  RequireRange(min_chroma, 0, 255, "min_chroma");
  RequireRange(red_hue_max, 0, 29, "red_hue_max");
  RequireRange(red_hue_min_wrap, 151, 180, "red_hue_min_wrap");
  RequireRange(blue_hue_min, 90, 150, "blue_hue_min");
  RequireRange(blue_hue_max, 90, 150, "blue_hue_max");
  RequireOrdered(blue_hue_min, blue_hue_max, "blue_hue_min", "blue_hue_max");
  RequireRange(yellow_hue_min, 0, 60, "yellow_hue_min");
  RequireRange(yellow_hue_max, 0, 60, "yellow_hue_max");
  RequireOrdered(yellow_hue_min, yellow_hue_max, "yellow_hue_min", "yellow_hue_max");
}

namespace detail {

ColorRules MakeColorRules(const ColorOptions& red_blue, const ColorOptions& yellow) {
  const auto s16 = [](int v) { return static_cast<std::int16_t>(v); };
  ColorRules k;
  k.red_blue = {s16(red_blue.min_saturation), s16(red_blue.min_value),
                s16(red_blue.min_chroma)};
  k.yellow = {s16(yellow.min_saturation), s16(yellow.min_value), s16(yellow.min_chroma)};
  k.red_lo = s16(2 * red_blue.red_hue_min_wrap - 360);
  k.red_hi = s16(2 * red_blue.red_hue_max);
  k.blue_lo = s16(2 * red_blue.blue_hue_min - 240);
  k.blue_hi = s16(2 * red_blue.blue_hue_max - 240);
  k.yellow_lo = s16(2 * yellow.yellow_hue_min - 60);
  k.yellow_hi = s16(2 * yellow.yellow_hue_max - 60);
  return k;
}

void RequireRgbImage(const cv::Mat& rgb, const char* what) {
  if (rgb.empty() || rgb.type() != CV_8UC3) {
    throw std::invalid_argument(std::string(what) + ": expected a non-empty CV_8UC3 RGB image");
  }
}

void LabelImage(const cv::Mat& rgb, const ColorRules& rules, cv::Mat& labels) {
  labels.create(rgb.size(), CV_8UC1);
  for (int y = 0; y < rgb.rows; ++y) {
    LabelRow(rgb.ptr<std::uint8_t>(y), labels.ptr<std::uint8_t>(y), rgb.cols, rules);
  }
}

}  // namespace detail

PixelColor ClassifyPixel(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                         const ColorOptions& options) {
  const std::uint8_t label = detail::LabelOf(r, g, b, detail::MakeColorRules(options, options));
  if (label & detail::kRedBit) return PixelColor::kRed;
  if (label & detail::kBlueBit) return PixelColor::kBlue;
  return PixelColor::kNeutral;
}

bool IsPixelYellow(std::uint8_t r, std::uint8_t g, std::uint8_t b, const ColorOptions& options) {
  const std::uint8_t label = detail::LabelOf(r, g, b, detail::MakeColorRules(options, options));
  return (label & detail::kYellowBit) != 0;
}

ColorMasks ClassifyImage(const cv::Mat& rgb, const ColorOptions& options) {
  detail::RequireRgbImage(rgb, "ClassifyImage");
  options.Validate();
  static_assert(detail::kRedBit == 1 && detail::kBlueBit == 2 && detail::kYellowBit == 4);
  const detail::ColorRules rules = detail::MakeColorRules(options, options);
  ColorMasks masks{cv::Mat(rgb.size(), CV_8UC1), cv::Mat(rgb.size(), CV_8UC1),
                   cv::Mat(rgb.size(), CV_8UC1)};
  thread_local std::vector<std::uint8_t> labels;  // one row, reused from call to call
  labels.resize(static_cast<std::size_t>(rgb.cols));
  for (int y = 0; y < rgb.rows; ++y) {
    detail::LabelRow(rgb.ptr<std::uint8_t>(y), labels.data(), rgb.cols, rules);
    SplitBit(labels.data(), rgb.cols, 0, masks.red.ptr<std::uint8_t>(y));
    SplitBit(labels.data(), rgb.cols, 1, masks.blue.ptr<std::uint8_t>(y));
    SplitBit(labels.data(), rgb.cols, 2, masks.yellow.ptr<std::uint8_t>(y));
  }
  return masks;
}

}  // namespace overwatch::vision
