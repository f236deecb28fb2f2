#pragma once
// Synthetic camera frames for the vision tests, drawn with OpenCV in RGB order. The base colours
// are those the simulator renders (before lighting): grey walls, yellow cover, a red/blue panel.
#include <cstdint>

#include <opencv2/core.hpp>

namespace overwatch::vision::testing {

inline const cv::Vec3b kPanelRed(215, 35, 35);
inline const cv::Vec3b kPanelBlue(35, 55, 210);
inline const cv::Vec3b kCoverYellow(235, 205, 40);
inline const cv::Vec3b kWallGrey(150, 150, 150);
inline const cv::Vec3b kFloor(118, 110, 100);
inline const cv::Vec3b kIntruderGreen(40, 170, 60);

// base * light, saturated.
cv::Vec3b Shade(const cv::Vec3b& base, double light);

// Grey wall above the horizon row (height / 2), floor below, both shaded by `light`.
cv::Mat ArenaBackground(cv::Size size, double light = 1.0);

// A squares x squares red/blue checkerboard filling `panel`; square (0, 0), top-left, is red.
// Square edges are at panel.x + round(i * panel.width / squares).
void DrawCheckerboard(cv::Mat& rgb, const cv::Rect& panel, int squares, double light = 1.0);

void FillRect(cv::Mat& rgb, const cv::Rect& rect, const cv::Vec3b& colour);

// Adds seeded Gaussian noise of `sigma` 8-bit levels to every channel, saturating.
void AddNoise(cv::Mat& rgb, double sigma, std::uint64_t seed);

// Every pixel multiplied by `gain`, saturating (a global lighting change).
cv::Mat ScaleBrightness(const cv::Mat& rgb, double gain);

// The centre of a rectangle in pixel-index coordinates: (x + (w - 1) / 2, y + (h - 1) / 2).
cv::Point2d Centre(const cv::Rect& r);

}  // namespace overwatch::vision::testing
