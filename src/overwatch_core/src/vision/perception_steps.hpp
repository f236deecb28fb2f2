#pragma once
// Internal: the perception functions as steps around one classification sweep.
//
// ClassifyFrame labels a frame row by row and feeds the streams that want the per-row counts
// (red/blue per checker cell, yellow per wall cell); each step then finishes from its stream and
// the label image. The public functions run the sweep for their own step; FrameAnalyzer runs it
// once for all of them and keeps the scratch buffers from frame to frame.
// Preconditions for every step: options passed Validate(), images are CV_8UC3 RGB / CV_8UC1
// labels of the same size, rows are fed in increasing order.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bin_grid.hpp"
#include "checker_cells.hpp"
#include "color_rules.hpp"
#include "overwatch/core/vision/movement.hpp"
#include "overwatch/core/vision/wall.hpp"
#include "overwatch/core/vision/waypoint.hpp"

namespace overwatch::vision::detail {

// Red and blue pixels per checker cell (FindWayPoint's neighbourhood test), one row at a time.
class CheckerCellStream {
 public:
  void Begin(cv::Size image, const WayPointOptions& options);
  std::uint8_t* SinkForRow(int y);  // packed nibble counts that row y adds to
  void End();                       // folds the last cell row and computes the support
  const CheckerCells& cells() const { return cells_; }

 private:
  CheckerCells cells_;
  std::vector<std::uint8_t> counts_;
  int cell_row_ = -1;
};

// Yellow pixels per wall cell (FindNearestWall), one row at a time.
class WallCellStream {
 public:
  void Begin(cv::Size image, const WallOptions& options);
  std::uint16_t* SinkForRow(int y);  // per-column yellow counts that row y adds to
  WallCells End(const WallOptions& options);

 private:
  cv::Size image_;
  BinGrid cells_;
  std::vector<std::uint16_t> counts_;
  Band band_;
};

class MovementStream;

// Labels rgb into labels (CV_8UC1, reallocated when needed), feeding the non-null streams
// (which the caller has begun, and ends afterwards). With `previous` (same size and type as rgb)
// each row pair also goes to `movement`, right after the row is labelled.
void ClassifyFrame(const cv::Mat& rgb, const ColorRules& rules, cv::Mat& labels,
                   CheckerCellStream* checker, WallCellStream* wall,
                   const cv::Mat* previous = nullptr, MovementStream* movement = nullptr);

struct WayPointScratch {
  CheckerCellStream checker;
  std::vector<std::uint8_t> need;
  std::vector<std::uint16_t> count;
  std::vector<std::uint16_t> row_sum;
  BinGrid bins;
};

// FindWayPoint once ClassifyFrame has fed scratch.checker (after scratch.checker.Begin).
// When `candidates` is non-null it receives the candidate mask.
WayPointEstimate EstimateWayPoint(const cv::Mat& labels, const WayPointOptions& options,
                                  WayPointScratch& scratch, cv::Mat* candidates = nullptr);

// Equation (1) per bin between two frames, one row pair at a time (LookForMovement).
class MovementStream {
 public:
  void Begin(cv::Size image, const MovementOptions& options);
  // Adds row y of both frames (3 * width bytes each); rows come in increasing order from 0.
  void AddRow(const std::uint8_t* previous, const std::uint8_t* current, int y);
  MovementEstimate End(const MovementOptions& options);  // folds the last band

 private:
  void FoldBand();
  cv::Size image_;
  int bin_ = 1;
  std::int32_t threshold_sq_ = 0;
  Band band_;
  std::vector<float> distance_;
  std::vector<std::uint16_t> moving_;
  std::vector<std::uint16_t> row_sum_;
  BinGrid bins_;
};

// LookForMovement on whole frames through `stream`.
MovementEstimate EstimateMovement(const cv::Mat& previous, const cv::Mat& current,
                                  const MovementOptions& options, MovementStream& stream);

// Rethrows Validate()'s std::invalid_argument of a nested options struct with `prefix` in front,
// e.g. "WayPointOptions.color: ColorOptions.min_value = 0: must be in [1, 255]".
template <typename Options>
void ValidateNested(const Options& options, const char* prefix) {
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(prefix) + ": " + e.what());
  }
}

}  // namespace overwatch::vision::detail
