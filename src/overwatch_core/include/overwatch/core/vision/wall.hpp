#pragma once
// FindNearestWall (ARL-MR-589 3.1.6): the yellow cover wall nearest the endpoint in the image.
#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"
#include "overwatch/core/vision/detection.hpp"

namespace overwatch::vision {

// Pixel lengths and counts are at the 320x240 reference; cell sizes scale with the frame
// (ScalePx) and the yellow count threshold scales with the cell area (e.g. 10x80 px cells and
// more than 160 yellow pixels at 640x480).
struct WallOptions {
  ColorOptions color;
  int cell_width_px = 5;         // [1, 1000]
  int cell_height_px = 40;       // [1, 1000]
  int min_yellow_per_cell = 40;  // [0, width * height - 1]; MORE yellow pixels than this: wall
  void Validate() const;
};

// The search region [lo_x, hi_x] (inclusive, clamped to the image) and the endpoint's x.
// lo_x and hi_x may come in either order (the seed sets one to the endpoint, one to an edge).
struct WallSearch {
  int lo_x = 0;
  int hi_x = -1;        // -1: the right edge of the image
  double waypoint_x = 0;
};

struct WallEstimate {
  DetectionStatus status = DetectionStatus::kNotEnoughPixels;
  cv::Point wall_point{-1, -1};  // (cx, cy): centre of the wall cell nearest waypoint_x
  int wall_x = -1;               // the x of that cell's edge nearer the endpoint (its first or
                                 // last pixel column)
  int wall_cells = 0;            // cells over threshold in the region
  double percent_yellow = 0;     // percent of the WHOLE image classified yellow
  bool found() const { return status == DetectionStatus::kFound; }
};

// Yellow pixels per cell of one frame: what FindNearestWall searches. Cells tile the frame from
// its top-left corner; the last column and row of cells may be smaller, and a smaller cell is
// wall when it holds more than the same FRACTION of yellow pixels.
struct WallCells {
  cv::Size image_px;          // the frame's size
  cv::Size cell_px{1, 1};     // the scaled cell size
  cv::Mat yellow_count;       // CV_32SC1, one element per cell (rows x cols of cells)
  int min_yellow_per_cell = 40;       // the option, at the reference cell area...
  int reference_cell_area_px = 200;   // ...which is this (5 x 40)
  double percent_yellow = 0;          // percent of the whole frame classified yellow

  cv::Rect CellRect(int row, int col) const;  // clipped to the frame
  bool IsWall(int row, int col) const;
};

// rgb: CV_8UC3 RGB. Throws std::invalid_argument on a bad image or invalid options.
WallCells CountWallCells(const cv::Mat& rgb, const WallOptions& options = {});

// A cell is in the region when its centre column lies in [lo_x, hi_x]. Among the wall cells
// there, the nearest is the one whose centre x is closest to waypoint_x (ties: the column with
// more yellow in its wall cells, then the left one); within that column, the cell with the most
// yellow (ties: the lower one, nearer the floor).
WallEstimate FindNearestWall(const WallCells& cells, const WallSearch& search);
WallEstimate FindNearestWall(const cv::Mat& rgb, const WallSearch& search,
                             const WallOptions& options = {});

}  // namespace overwatch::vision
