#pragma once
// Pixel colour classes of ARL-MR-589 3.1.2 (ClassifyPixel) and 3.1.3 (IsPixelYellow).
//
// Contract: every image in overwatch_core is a CV_8UC3 cv::Mat in RGB channel order
// (the order of sensor_msgs/Image "rgb8"), never OpenCV's default BGR.
// Classification works in HSV so that it is insensitive to brightness: a colour is decided by
// hue, with minimum saturation and value floors so that dark or grey pixels stay NEUTRAL.
#include <cstdint>
#include <string_view>

#include <opencv2/core.hpp>

namespace overwatch::vision {

enum class PixelColor : std::uint8_t { kNeutral = 0, kRed = 1, kBlue = 2, kYellow = 3 };

std::string_view to_string(PixelColor c);

// Thresholds in OpenCV's 8-bit HSV scale (H in [0,180), S and V in [0,255]).
struct ColorOptions {
  int min_saturation = 90;   // below: grey/white, NEUTRAL whatever the hue
  int min_value = 40;        // below: too dark to judge, NEUTRAL
  int red_hue_max = 8;       // red is H <= red_hue_max or H >= red_hue_min_wrap
  int red_hue_min_wrap = 170;
  int blue_hue_min = 100;
  int blue_hue_max = 130;
  int yellow_hue_min = 20;
  int yellow_hue_max = 35;
  // Throws std::invalid_argument naming the field when a value is out of range.
  void Validate() const;
};

// RED, BLUE or NEUTRAL (the seed's ClassifyPixel never answers YELLOW).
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
ColorMasks ClassifyImage(const cv::Mat& rgb, const ColorOptions& options = {});

}  // namespace overwatch::vision
