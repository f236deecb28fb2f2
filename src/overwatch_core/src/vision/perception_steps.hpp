#pragma once
// Internal: the perception functions as steps over a label image (LabelImage), each with scratch
// buffers that a caller may keep between frames. The public functions allocate fresh scratch per
// call; FrameAnalyzer keeps one set.
// Preconditions for every step: options passed Validate(), images are CV_8UC3 / CV_8UC1 of the
// same size.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "bin_grid.hpp"
#include "checker_cells.hpp"
#include "overwatch/core/vision/movement.hpp"
#include "overwatch/core/vision/wall.hpp"
#include "overwatch/core/vision/waypoint.hpp"

namespace overwatch::vision::detail {

struct WayPointScratch {
  std::vector<std::uint8_t> column_counts;  // packed red/blue nibbles (CountRedBlue)
  std::vector<std::uint8_t> need;
  std::vector<std::uint16_t> count;
  std::vector<std::uint16_t> row_sum;
  CheckerCells cells;
  BinGrid bins;
};

// FindWayPoint over labels. When `candidates` is non-null it receives the candidate mask.
WayPointEstimate EstimateWayPoint(const cv::Mat& labels, const WayPointOptions& options,
                                  WayPointScratch& scratch, cv::Mat* candidates = nullptr);

struct WallScratch {
  std::vector<std::uint16_t> count;
  BinGrid cells;
};

WallCells CountWallCellsInLabels(const cv::Mat& labels, const WallOptions& options,
                                 WallScratch& scratch);

struct MovementScratch {
  std::vector<float> distance;
  std::vector<std::uint16_t> moving;
  std::vector<std::uint16_t> row_sum;
  BinGrid bins;
};

MovementEstimate EstimateMovement(const cv::Mat& previous, const cv::Mat& current,
                                  const MovementOptions& options, MovementScratch& scratch);

// Rethrows Validate()'s std::invalid_argument of a nested options struct with `prefix` in front,
// e.g. "WayPointOptions.color: ColorOptions.min_value = 0: must be in [1, 255]".
template <typename Options>
void ValidateNested(const Options& options, const char* prefix);

}  // namespace overwatch::vision::detail

#include <stdexcept>
#include <string>

template <typename Options>
void overwatch::vision::detail::ValidateNested(const Options& options, const char* prefix) {
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(prefix) + ": " + e.what());
  }
}
