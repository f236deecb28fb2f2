#pragma once
// Internal: the "red near blue, blue near red" test of FindWayPoint, evaluated on a grid of small
// square cells instead of per pixel, so that its cost does not grow with the radius.
//
// A cell is cell_px x cell_px pixels, cell_px a power of two (1, 2, 4 or 8). Each cell counts its
// red and its blue pixels; summing those counts over the (2 radius_cells + 1)^2 cells around a
// pixel's cell counts the other colour's pixels in a square window that reaches at least
// radius_px and at most radius_cells * cell_px + cell_px - 1 pixels (Chebyshev) from the pixel.
// A pixel has support when that count reaches min_support: one stray noise pixel of the other
// colour is not a checkerboard.
// Each cell row also records the span of cell columns holding its colour, so the window sums
// are computed only where a colour is within reach (in an arena frame: around the panel); a
// colour present in most cell rows (noise) takes integral images over the whole grid instead.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace overwatch::vision::detail {

struct CheckerGeometry {
  int cell_px = 1;       // power of two in [1, 8]
  int radius_cells = 1;  // ceil(radius_px / cell_px)
  int min_support = 1;   // pixels of the other colour needed in the window, >= 1
};
// cell_px is the largest power of two <= radius_px / 3 (at least 1, at most 8).
// Preconditions: radius_px >= 1, min_support >= 1.
CheckerGeometry MakeCheckerGeometry(int radius_px, int min_support);

class CheckerCells {
 public:
  void Reset(cv::Size image, CheckerGeometry geometry);
  const CheckerGeometry& geometry() const { return geometry_; }
  int rows() const { return rows_; }

  // Records cell row `cell_row`; packed[x] holds the red (low nibble) and blue (high nibble)
  // counts of column x over that cell row's image rows (see LabelSinks::red_blue). Returns
  // false when every count is 0 (most rows of an arena frame), so the caller need not clear
  // `packed` for the next cell row.
  bool AddCellRow(int cell_row, const std::uint8_t* packed);
  // Call once after every cell row was added.
  void ComputeSupport();
  // need[x] (length = image width) for the image rows of cell row `cell_row`: kRedBit where blue
  // has support, kBlueBit where red has. A pixel is a candidate when (label & need) != 0.
  // Returns false when every need[x] is 0 (no pixel of these rows can be a candidate).
  bool NeedRow(int cell_row, std::uint8_t* need) const;

  // Cell columns [lo, hi] of one cell row that hold a colour (lo > hi: none).
  struct Span {
    int lo = 1;
    int hi = 0;
    bool empty() const { return lo > hi; }
  };

 private:
  struct Colour {
    cv::Mat count;             // CV_8UC1 rows_ x cols_, pixels per cell (<= 64)
    std::vector<Span> spans;   // per cell row
    std::vector<int> column_sums;  // scratch of ComputeSupport: window sums per cell column
  };
  // near = 255 where the window sum of the colour reaches min_support (column_sums holds the
  // window's rows); returns false when no cell of the row does.
  bool WindowRow(const Colour& colour, int cell_row, std::uint8_t* near);

  cv::Size image_;
  CheckerGeometry geometry_;
  int cols_ = 0;
  int rows_ = 0;
  Colour red_, blue_;
  cv::Mat near_red_, near_blue_;    // CV_8UC1, 255 where the window sum reaches min_support
  std::vector<std::uint8_t> any_near_;  // per cell row: a near_red_ or near_blue_ cell is set
  std::vector<int> prefix_;             // scratch of WindowRow
  cv::Mat integral_;                    // scratch of the dense path (CV_32S)
};

}  // namespace overwatch::vision::detail
