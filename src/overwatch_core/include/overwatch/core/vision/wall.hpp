#pragma once
// FindNearestWall (ARL-MR-589 3.1.6): the yellow cover wall nearest the endpoint in the image.
#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"
#include "overwatch/core/vision/detection.hpp"

namespace overwatch::vision {

// Pixel lengths and counts are at the 320x240 reference; cell sizes scale with the frame and
// the yellow count threshold scales with the cell area.
struct WallOptions {
  ColorOptions color;
  int cell_width_px = 5;
  int cell_height_px = 40;
  int min_yellow_per_cell = 40;  // a cell with MORE yellow pixels than this is wall
  void Validate() const;
};

// The search region [lo_x, hi_x] (inclusive, clamped to the image) and the endpoint's x.
struct WallSearch {
  int lo_x = 0;
  int hi_x = -1;        // -1: the right edge of the image
  double waypoint_x = 0;
};

struct WallEstimate {
  DetectionStatus status = DetectionStatus::kNotEnoughPixels;
  cv::Point wall_point{-1, -1};  // (cx, cy): centre of the wall cell nearest waypoint_x
  int wall_x = -1;               // the x of that cell's edge nearer the endpoint
  int wall_cells = 0;            // cells over threshold in the region
  double percent_yellow = 0;     // percent of the WHOLE image classified yellow
  bool found() const { return status == DetectionStatus::kFound; }
};

WallEstimate FindNearestWall(const cv::Mat& rgb, const WallSearch& search,
                             const WallOptions& options = {});

}  // namespace overwatch::vision
