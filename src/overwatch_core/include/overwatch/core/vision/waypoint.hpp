#pragma once
// FindWayPoint (ARL-MR-589 3.1.4): locate the red/blue checkerboard endpoint beacon.
#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"
#include "overwatch/core/vision/detection.hpp"

namespace overwatch::vision {

// Pixel lengths are at the 320x240 reference and scaled to the frame (see ScalePx).
struct WayPointOptions {
  ColorOptions color;
  int bin_px = 20;             // square bins of the second estimate
  int checker_radius_px = 6;   // a red candidate needs blue within this radius, and vice versa
  int min_total_hits = 30;     // fewer candidates in the frame -> kNotEnoughPixels
  int min_bin_hits = 10;       // fewer candidates in the best bin -> kNotEnoughPixels
  void Validate() const;       // throws std::invalid_argument naming the field
};

struct WayPointEstimate {
  DetectionStatus status = DetectionStatus::kNotEnoughPixels;
  cv::Point2d centroid{-1, -1};  // (cx, cy): centroid of every candidate pixel, image coords
  cv::Point2d best_bin{-1, -1};  // (cbx, cby): centroid of the candidates in the fullest bin
  int total_hits = 0;
  int max_bin_hits = 0;
  bool found() const { return status == DetectionStatus::kFound; }
};

// A candidate pixel is red with blue within checker_radius_px, or blue with red within it, so a
// plain red or plain blue surface yields only its edge against the other colour, never a blob.
WayPointEstimate FindWayPoint(const cv::Mat& rgb, const WayPointOptions& options = {});

// The candidate mask (CV_8UC1, 255 = candidate) that FindWayPoint counts; for debug images.
cv::Mat CheckerboardCandidates(const cv::Mat& rgb, const WayPointOptions& options = {});

}  // namespace overwatch::vision
