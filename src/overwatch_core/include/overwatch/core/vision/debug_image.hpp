#pragma once
// PrintImage / PrintYellowImage (ARL-MR-589 3.5.2, 3.5.3): annotated debug frames.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"

namespace overwatch::vision {

// PrintImage: the frame with a white 20x20 (reference-scaled) grid, the whole-image estimate
// (cx, cy) highlighted in cyan, the best-bin estimate (cbx, cby) in yellow, and a vertical
// magenta line at desired_x. Negative coordinates are not drawn. Returns an RGB image.
cv::Mat RenderWayPointImage(const cv::Mat& rgb, cv::Point2d whole, cv::Point2d best_bin,
                            double desired_x);

// PrintYellowImage: yellow-classified pixels in yellow, others in neutral grey, the grid,
// vertical lines at wall_x and desired_wall_x, and the search region [lo_x, hi_x] bounds.
cv::Mat RenderYellowImage(const cv::Mat& rgb, int wall_x, int desired_wall_x, int lo_x, int hi_x,
                          const ColorOptions& color = {});

// Where debug images go and how they are named:
//   <dir>/<robot>_cam<camera>_<kind>_<number padded to 5>.{ppm,png}
struct DebugImageName {
  std::string robot;   // e.g. "r4"
  int camera = 0;      // 0 left, 1 right
  int number = 0;      // image number
  std::string kind;    // "image" (PrintImage) or "yellow" (PrintYellowImage)
  std::string Stem() const;
};

// Writes the RGB image as ASCII PPM (P3, as the seed did) and as PNG. Returns the paths written.
// Throws std::runtime_error naming the path when a file cannot be written.
std::vector<std::string> WriteDebugImage(const std::string& dir, const DebugImageName& name,
                                         const cv::Mat& rgb);

}  // namespace overwatch::vision
