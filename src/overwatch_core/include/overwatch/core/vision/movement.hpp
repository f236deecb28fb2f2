#pragma once
// LookForMovement (ARL-MR-589 3.1.8): change between successive frames of one camera.
#include <opencv2/core.hpp>

namespace overwatch::vision {

struct MovementOptions {
  double moving_distance = 60.0;  // equation (1) colour distance above which a pixel is moving
  int bin_px = 20;                // at the 320x240 reference
  int min_moving_pixels = 25;     // at the reference; fewer moving pixels -> no movement
  double min_bin_average = 20.0;  // the fullest bin's mean distance must exceed this too
  void Validate() const;
};

struct MovementEstimate {
  double average_diff = 0;        // mean colour distance over the whole frame
  double max_bin_average_diff = 0;
  cv::Point2d centroid{-1, -1};   // (bx, by) of the moving pixels; (-1,-1) when none
  int moving_pixels = 0;
  bool detected = false;          // moving_pixels and max_bin_average_diff over their floors
};

// previous and current: CV_8UC3 RGB frames of the same size from the same camera.
// Precondition (asserted): same size and type.
MovementEstimate LookForMovement(const cv::Mat& previous, const cv::Mat& current,
                                 const MovementOptions& options = {});

}  // namespace overwatch::vision
