#pragma once
// The red-or-blue region around a point: what a behavior measures once FindWayPoint has put the
// beacon near that point (its squares touch, so red and blue together form one solid blob).
#include <optional>

#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"

namespace overwatch::vision {

// Among the 8-connected regions of pixels that ClassifyPixel calls RED or BLUE (the two together
// form one class) and that have at least one pixel inside `window`, the one with the most
// pixels, as its bounding box. Ties go to the region whose first pixel in `window` (raster
// order) comes first. Empty when `window` (clipped to the image) holds no such pixel.
//
// The same answer as cv::connectedComponentsWithStats on the red|blue mask of ClassifyImage
// followed by a raster scan of the window that keeps the first label of strictly larger area
// (tested), but the work is the window plus the regions it touches, not the whole frame.
// rgb: CV_8UC3 RGB (throws std::invalid_argument otherwise, or on invalid options).
std::optional<cv::Rect> RedBlueBlobNear(const cv::Mat& rgb, const cv::Rect& window,
                                        const ColorOptions& options = {});

}  // namespace overwatch::vision
