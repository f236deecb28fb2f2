#pragma once
// Pixel colour classes of ARL-MR-589 3.1.2 (ClassifyPixel) and 3.1.3 (IsPixelYellow).
//
// Contract: every image in overwatch_core is a CV_8UC3 cv::Mat in RGB channel order
// (the order of sensor_msgs/Image "rgb8"), never OpenCV's default BGR.
// Classification works in HSV so that it is insensitive to brightness: a colour is decided by
// hue, with minimum saturation and value floors so that dark or grey pixels stay NEUTRAL, and a
// floor on the chroma C = max - min so that sensor noise on dark pixels (tiny C, but large
// relative saturation) stays NEUTRAL too.
//
// Exact rule (V = max(R,G,B), C = V - min(R,G,B), h = hue in degrees, all unrounded):
//   coloured at all : V >= min_value, C >= min_chroma and 255 C >= min_saturation V
//   RED             : max is R and h in [2 red_hue_min_wrap - 360, 2 red_hue_max] (wrapping 0)
//   BLUE            : max is B and h in [2 blue_hue_min, 2 blue_hue_max]
//   YELLOW          : min is B and h in [2 yellow_hue_min, 2 yellow_hue_max]
// This is OpenCV's RGB2HSV + inRange up to OpenCV's rounding of H and S (at most one unit, only
// at a threshold). Integer arithmetic throughout; the whole-image versions agree bit for bit.
#include <cstdint>
#include <string_view>

#include <opencv2/core.hpp>

namespace overwatch::vision {

enum class PixelColor : std::uint8_t { kNeutral = 0, kRed = 1, kBlue = 2, kYellow = 3 };

std::string_view to_string(PixelColor c);

// Thresholds in OpenCV's 8-bit HSV scale (H in [0,180), S and V in [0,255]).
struct ColorOptions {
  int min_saturation = 90;   // [1, 255]; below: grey/white, NEUTRAL whatever the hue
  int min_value = 40;        // [1, 255]; below: too dark to judge, NEUTRAL
  int min_chroma = 50;       // [0, 255]; C = max - min below this: NEUTRAL (noise floor; the
                             // simulator's darkest red/blue/yellow have C >= 74)
  int red_hue_max = 8;       // [0, 29]; red is H <= red_hue_max or H >= red_hue_min_wrap
  int red_hue_min_wrap = 170;  // [151, 180]; 180: no wrapped part
  int blue_hue_min = 100;    // [90, 150], <= blue_hue_max
  int blue_hue_max = 130;    // [90, 150]
  int yellow_hue_min = 20;   // [0, 60], <= yellow_hue_max
  int yellow_hue_max = 35;   // [0, 60]
  // Throws std::invalid_argument naming the field, its value and the allowed range. The ranges
  // keep each hue band inside the sextant formula it is tested with (see the rule above).
  void Validate() const;
};

// RED, BLUE or NEUTRAL (the seed's ClassifyPixel never answers YELLOW).
// Precondition for the per-pixel functions: options.Validate() passes (not re-checked per pixel).
PixelColor ClassifyPixel(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                         const ColorOptions& options = {});
bool IsPixelYellow(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                   const ColorOptions& options = {});

// Whole-image versions. Output: CV_8UC1 of the same size, 255 where the class holds, else 0.
struct ColorMasks {
  cv::Mat red;
  cv::Mat blue;
  cv::Mat yellow;
};
// rgb: CV_8UC3 RGB, any size (throws std::invalid_argument otherwise, or on invalid options).
ColorMasks ClassifyImage(const cv::Mat& rgb, const ColorOptions& options = {});

}  // namespace overwatch::vision
