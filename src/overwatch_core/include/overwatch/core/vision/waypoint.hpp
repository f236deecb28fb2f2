#pragma once
// FindWayPoint (ARL-MR-589 3.1.4): locate the red/blue checkerboard endpoint beacon.
#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"
#include "overwatch/core/vision/detection.hpp"

namespace overwatch::vision {

// Pixel lengths are at the 320x240 reference and scaled to the frame (ScalePx); the hit counts
// are areas and scale with its square (ScaleCount): 640x480 needs four times as many hits.
struct WayPointOptions {
  ColorOptions color;
  int bin_px = 20;             // [1, 1000]; square bins of the second estimate
  int checker_radius_px = 6;   // [1, 100]; a red candidate needs blue within this radius, and
                               // vice versa...
  int min_checker_support = 8; // [1, 1000]; ...at least this many pixels of it (an area): a
                               // stray noise pixel of the other colour is not a checkerboard
  int min_total_hits = 30;     // >= 1; fewer candidates in the frame -> kNotEnoughPixels
  int min_bin_hits = 10;       // >= 1; fewer candidates in the best bin -> kNotEnoughPixels
  void Validate() const;       // throws std::invalid_argument naming the field
};

struct WayPointEstimate {
  DetectionStatus status = DetectionStatus::kNotEnoughPixels;
  // Both estimates are filled whenever total_hits > 0 (even when status says the evidence is
  // too weak), else they stay (-1, -1). Image pixel coordinates, x right, y down.
  cv::Point2d centroid{-1, -1};  // (cx, cy): centroid of every candidate pixel, image coords
  cv::Point2d best_bin{-1, -1};  // (cbx, cby): centroid of the candidates in the fullest bin
  int total_hits = 0;
  int max_bin_hits = 0;          // candidates in the fullest bin (first in raster order on ties)
  bool found() const { return status == DetectionStatus::kFound; }
};

// A candidate pixel is red with at least min_checker_support blue pixels within
// checker_radius_px, or blue with as many red ones within it, so a plain red or plain blue
// surface yields only its edge against the other colour, never a blob, and sensor noise that
// turns isolated grey pixels red or blue yields nothing.
// "Within" is the Chebyshev distance, evaluated on a grid of small cells: the radius is rounded
// up by at most cell - 1 pixels, cell = the largest power of two <= radius / 3 (<= 8), e.g.
// within 6-7 px at 320x240 and within 12-15 px at 640x480.
// Bins tile the frame from its top-left corner (edge bins may be smaller).
// rgb: CV_8UC3 RGB. Throws std::invalid_argument on a bad image or invalid options.
WayPointEstimate FindWayPoint(const cv::Mat& rgb, const WayPointOptions& options = {});

// The candidate mask (CV_8UC1, 255 = candidate) that FindWayPoint counts; for debug images.
cv::Mat CheckerboardCandidates(const cv::Mat& rgb, const WayPointOptions& options = {});

}  // namespace overwatch::vision
