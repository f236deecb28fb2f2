#include "overwatch/core/vision/color.hpp"

#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

using ::testing::HasSubstr;
using testing::Shade;

PixelColor Classify(const cv::Vec3b& c, const ColorOptions& o = {}) {
  return ClassifyPixel(c[0], c[1], c[2], o);
}
bool Yellow(const cv::Vec3b& c, const ColorOptions& o = {}) {
  return IsPixelYellow(c[0], c[1], c[2], o);
}

TEST(ColorTest, SimulatorColoursClassifyAsIntended) {
  EXPECT_EQ(Classify(testing::kPanelRed), PixelColor::kRed);
  EXPECT_EQ(Classify(testing::kPanelBlue), PixelColor::kBlue);
  EXPECT_TRUE(Yellow(testing::kCoverYellow));
  for (const cv::Vec3b& neutral : {testing::kWallGrey, testing::kFloor, testing::kIntruderGreen,
                                   cv::Vec3b(255, 255, 255), cv::Vec3b(0, 0, 0)}) {
    EXPECT_EQ(Classify(neutral), PixelColor::kNeutral) << neutral;
    EXPECT_FALSE(Yellow(neutral)) << neutral;
  }
  EXPECT_FALSE(Yellow(testing::kPanelRed));
  EXPECT_FALSE(Yellow(testing::kPanelBlue));
}

TEST(ColorTest, ClassesDoNotDependOnBrightness) {
  // From the simulator's darkest shading (0.45) to overexposure.
  for (double light : {0.35, 0.45, 0.6, 0.8, 1.0, 1.1}) {
    EXPECT_EQ(Classify(Shade(testing::kPanelRed, light)), PixelColor::kRed) << light;
    EXPECT_EQ(Classify(Shade(testing::kPanelBlue, light)), PixelColor::kBlue) << light;
    EXPECT_TRUE(Yellow(Shade(testing::kCoverYellow, light))) << light;
    EXPECT_EQ(Classify(Shade(testing::kWallGrey, light)), PixelColor::kNeutral) << light;
  }
  // Too dark to judge: V below min_value.
  EXPECT_EQ(Classify(Shade(testing::kPanelRed, 0.15)), PixelColor::kNeutral);
}

TEST(ColorTest, ChromaFloorKeepsDarkNoiseNeutral) {
  // S = 255 * 25 / 50 = 127 passes the saturation floor; C = 25 is sensor-noise sized.
  const cv::Vec3b dark_noise(50, 25, 25);
  EXPECT_EQ(Classify(dark_noise), PixelColor::kNeutral);
  ColorOptions no_floor;
  no_floor.min_chroma = 0;
  EXPECT_EQ(Classify(dark_noise, no_floor), PixelColor::kRed);
}

TEST(ColorTest, HueBoundsAreInclusiveAtTwiceTheOpenCvUnits) {
  // V = 100, min = 40, C = 60, max is R: hue = 60 (G - B) / C degrees = G - 40.
  EXPECT_EQ(Classify({100, 56, 40}), PixelColor::kRed);      // 16 deg = 2 * red_hue_max
  EXPECT_EQ(Classify({100, 57, 40}), PixelColor::kNeutral);  // 17 deg
  // Wrapped side: hue = -(B - 40) = -20 deg = 2 * 170 - 360.
  EXPECT_EQ(Classify({100, 40, 60}), PixelColor::kRed);
  EXPECT_EQ(Classify({100, 40, 61}), PixelColor::kNeutral);
  // max is B, C = 60: hue = 240 + (R - G) degrees; blue in [200, 260].
  EXPECT_EQ(Classify({40, 80, 100}), PixelColor::kBlue);     // 200 deg
  EXPECT_EQ(Classify({40, 81, 100}), PixelColor::kNeutral);  // 199 deg
  EXPECT_EQ(Classify({60, 40, 100}), PixelColor::kBlue);     // 260 deg
  EXPECT_EQ(Classify({61, 40, 100}), PixelColor::kNeutral);  // 261 deg
  // min is B, C = 60: hue = 60 + (G - R) degrees; yellow in [40, 70].
  EXPECT_TRUE(Yellow({100, 80, 40}));   // 40 deg
  EXPECT_FALSE(Yellow({100, 79, 40}));  // 39 deg
  EXPECT_TRUE(Yellow({90, 100, 40}));   // 70 deg
  EXPECT_FALSE(Yellow({89, 100, 40}));  // 71 deg
}

TEST(ColorTest, SaturationAndValueFloorsAreInclusive) {
  // 255 C >= 90 V: with V = 255, C = 90 passes and C = 89 does not (min_chroma off).
  ColorOptions o;
  o.min_chroma = 0;
  EXPECT_EQ(Classify({255, 165, 165}, o), PixelColor::kRed);
  EXPECT_EQ(Classify({255, 166, 166}, o), PixelColor::kNeutral);
  EXPECT_EQ(Classify({40, 0, 0}, o), PixelColor::kRed);  // V = min_value
  EXPECT_EQ(Classify({39, 0, 0}, o), PixelColor::kNeutral);
}

// The rule is OpenCV's RGB2HSV + inRange except for OpenCV's rounding of H and S: wherever the two
// disagree, OpenCV's H or S must be within one unit of a threshold.
TEST(ColorTest, AgreesWithOpenCvHsvExceptAtRoundedThresholds) {
  ColorOptions o;
  o.min_chroma = 0;  // OpenCV has no chroma floor
  cv::Mat rgb(256, 256, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(rgb, cv::RNG::UNIFORM, 0, 256);
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  const ColorMasks masks = ClassifyImage(rgb, o);
  const auto near = [](int v, int t) { return std::abs(v - t) <= 1; };
  int disagreements = 0;
  for (int y = 0; y < rgb.rows; ++y) {
    for (int x = 0; x < rgb.cols; ++x) {
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      const int h = p[0], s = p[1], v = p[2];
      const bool valid = s >= o.min_saturation && v >= o.min_value;
      const bool red = valid && (h <= o.red_hue_max || h >= o.red_hue_min_wrap);
      const bool blue = valid && h >= o.blue_hue_min && h <= o.blue_hue_max;
      const bool yellow = valid && h >= o.yellow_hue_min && h <= o.yellow_hue_max;
      if (red == (masks.red.at<uchar>(y, x) != 0) && blue == (masks.blue.at<uchar>(y, x) != 0) &&
          yellow == (masks.yellow.at<uchar>(y, x) != 0)) {
        continue;
      }
      ++disagreements;
      const bool at_threshold =
          near(s, o.min_saturation) || near(h, o.red_hue_max) || near(h, o.red_hue_min_wrap) ||
          near(h, o.blue_hue_min) || near(h, o.blue_hue_max) || near(h, o.yellow_hue_min) ||
          near(h, o.yellow_hue_max) || h <= 1 || h >= 179;
      EXPECT_TRUE(at_threshold) << "rgb " << rgb.at<cv::Vec3b>(y, x) << " hsv " << p;
    }
  }
  EXPECT_LT(disagreements, rgb.total() / 50);  // rare: only at the thresholds
}

TEST(ColorTest, ClassifyImageMatchesThePerPixelFunctions) {
  cv::Mat rgb(37, 333, CV_8UC3);  // odd width: exercises the SIMD row tails
  cv::RNG rng(11);
  rng.fill(rgb, cv::RNG::UNIFORM, 0, 256);
  const ColorMasks masks = ClassifyImage(rgb);
  for (int y = 0; y < rgb.rows; ++y) {
    for (int x = 0; x < rgb.cols; ++x) {
      const cv::Vec3b c = rgb.at<cv::Vec3b>(y, x);
      const PixelColor expected = Classify(c);
      EXPECT_EQ(masks.red.at<uchar>(y, x) != 0, expected == PixelColor::kRed);
      EXPECT_EQ(masks.blue.at<uchar>(y, x) != 0, expected == PixelColor::kBlue);
      EXPECT_EQ(masks.yellow.at<uchar>(y, x) != 0, Yellow(c));
    }
  }
  EXPECT_EQ(masks.red.type(), CV_8UC1);
  EXPECT_EQ(masks.red.size(), rgb.size());
}

TEST(ColorTest, ClassifyImageRejectsNonRgbImages) {
  EXPECT_THROW(ClassifyImage(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(ClassifyImage(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(ClassifyImage(cv::Mat(4, 4, CV_16UC3)), std::invalid_argument);
}

TEST(ColorTest, ValidateNamesTheFieldAndRange) {
  const auto message = [](auto mutate) {
    ColorOptions o;
    mutate(o);
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NO_THROW(ColorOptions{}.Validate());
  EXPECT_THAT(message([](ColorOptions& o) { o.min_value = 0; }),
              HasSubstr("ColorOptions.min_value = 0: must be in [1, 255]"));
  EXPECT_THAT(message([](ColorOptions& o) { o.min_saturation = 256; }),
              HasSubstr("min_saturation"));
  EXPECT_THAT(message([](ColorOptions& o) { o.red_hue_max = 30; }), HasSubstr("red_hue_max"));
  EXPECT_THAT(message([](ColorOptions& o) { o.red_hue_min_wrap = 150; }),
              HasSubstr("red_hue_min_wrap"));
  EXPECT_THAT(message([](ColorOptions& o) { o.blue_hue_min = 131; }),
              HasSubstr("blue_hue_min = 131: must be <= blue_hue_max = 130"));
  EXPECT_THAT(message([](ColorOptions& o) { o.yellow_hue_max = 61; }),
              HasSubstr("yellow_hue_max"));
  EXPECT_THAT(message([](ColorOptions& o) { o.min_chroma = -1; }), HasSubstr("min_chroma"));
}

TEST(ColorTest, ToStringNamesEveryColour) {
  EXPECT_EQ(to_string(PixelColor::kNeutral), "NEUTRAL");
  EXPECT_EQ(to_string(PixelColor::kRed), "RED");
  EXPECT_EQ(to_string(PixelColor::kBlue), "BLUE");
  EXPECT_EQ(to_string(PixelColor::kYellow), "YELLOW");
}

}  // namespace
}  // namespace overwatch::vision
