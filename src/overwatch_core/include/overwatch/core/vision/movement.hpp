#pragma once
// LookForMovement (ARL-MR-589 3.1.8): change between successive frames of one camera.
#include <opencv2/core.hpp>

namespace overwatch::vision {

// Pixel lengths and counts are at the 320x240 reference and scale with the frame (ScalePx for
// bin_px, ScaleCount for min_moving_pixels).
struct MovementOptions {
  double moving_distance = 60.0;  // (0, 442]; equation (1) distance above which a pixel moves
  int bin_px = 20;                // [1, 1000]; at the 320x240 reference
  int min_moving_pixels = 25;     // >= 1; at the reference; fewer moving pixels -> no movement
  // >= 0: the fullest bin's mean distance must exceed the frame's mean distance by more than
  // this. Sensor noise and global lighting changes raise every bin alike, so they cancel.
  double min_bin_average = 20.0;
  void Validate() const;
};

struct MovementEstimate {
  double average_diff = 0;        // mean colour distance D over the whole frame (all pixels)
  double max_bin_average_diff = 0;  // the largest mean D of a bin (bins tile the frame from its
                                    // top-left corner; edge bins may be smaller)
  cv::Point2d centroid{-1, -1};   // (bx, by) of the moving pixels; (-1,-1) when none
  int moving_pixels = 0;          // pixels with D > moving_distance (the seed's return value)
  bool detected = false;          // moving_pixels and the bin excess over their floors
};

// previous and current: CV_8UC3 RGB frames of the same size from the same camera. Throws
// std::invalid_argument when they are empty, not CV_8UC3 or of different sizes, or on invalid
// options. D is equation (1), sqrt(dR^2 + dG^2 + dB^2); the moving test is exact in integers.
MovementEstimate LookForMovement(const cv::Mat& previous, const cv::Mat& current,
                                 const MovementOptions& options = {});

}  // namespace overwatch::vision
