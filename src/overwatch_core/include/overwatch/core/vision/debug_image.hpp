#pragma once
// PrintImage / PrintYellowImage (ARL-MR-589 3.5.2, 3.5.3): annotated debug frames.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"

namespace overwatch::vision {

// Colours of the annotations, RGB.
inline const cv::Scalar kGridColor(255, 255, 255);        // white
inline const cv::Scalar kWholeEstimateColor(0, 255, 255); // cyan
inline const cv::Scalar kBestBinColor(255, 255, 0);       // yellow
inline const cv::Scalar kDesiredColor(255, 0, 255);       // magenta
inline const cv::Scalar kYellowPixelColor(255, 255, 0);   // yellow
inline const cv::Scalar kNeutralPixelColor(128, 128, 128);// grey
inline const cv::Scalar kWallLineColor(255, 0, 0);        // red
inline const cv::Scalar kRegionColor(0, 255, 255);        // cyan

// PrintImage: the frame with a white grid of ScalePx(20)-pixel cells (lines at multiples of the
// cell), the whole-image estimate (cx, cy) highlighted in cyan and the best-bin estimate
// (cbx, cby) in yellow (each a filled square of side 2 * ScalePx(1) + 1 centred on the rounded
// point, drawn last), and a vertical magenta line at desired_x. Coordinates outside the image
// (e.g. the -1 of "no estimate") are not drawn. rgb: CV_8UC3 RGB; returns a new RGB image.
cv::Mat RenderWayPointImage(const cv::Mat& rgb, cv::Point2d whole, cv::Point2d best_bin,
                            double desired_x);

// PrintYellowImage: yellow-classified pixels in yellow, all others in neutral grey, the grid,
// vertical lines at the search bounds lo_x and hi_x (cyan), at desired_wall_x (magenta) and at
// wall_x (red, drawn last). Columns outside the image are not drawn.
cv::Mat RenderYellowImage(const cv::Mat& rgb, int wall_x, int desired_wall_x, int lo_x, int hi_x,
                          const ColorOptions& color = {});

// Where debug images go and how they are named:
//   <dir>/<robot>_cam<camera>_<kind>_<number padded to 5>.{ppm,png}
struct DebugImageName {
  std::string robot;   // e.g. "r4"
  int camera = 0;      // 0 left, 1 right
  int number = 0;      // image number
  std::string kind;    // "image" (PrintImage) or "yellow" (PrintYellowImage)
  std::string Stem() const;  // e.g. "r4_cam1_image_00042"
};

// Writes the RGB image as ASCII PPM (P3, as the seed did) and as PNG, creating `dir` if needed.
// Returns the paths written, PPM first. Throws std::invalid_argument for an empty or non-CV_8UC3
// image, an empty robot or kind, one containing '/', or a negative camera or number; throws
// std::runtime_error naming the path when a directory or file cannot be written.
std::vector<std::string> WriteDebugImage(const std::string& dir, const DebugImageName& name,
                                         const cv::Mat& rgb);

}  // namespace overwatch::vision
