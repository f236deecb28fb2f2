#pragma once
// One camera frame's perception: FindWayPoint, the wall cells FindNearestWall searches, and
// LookForMovement against the previous frame, with the frame classified only once.
//
// FrameAnalyzer gives the same numbers as calling FindWayPoint, CountWallCells and
// LookForMovement separately with the same options; it is faster because the colour labels are
// computed once and its scratch buffers are reused from frame to frame.
#include <memory>
#include <optional>
#include <string_view>

#include <opencv2/core.hpp>

#include "overwatch/core/vision/movement.hpp"
#include "overwatch/core/vision/wall.hpp"
#include "overwatch/core/vision/waypoint.hpp"

namespace overwatch::vision {

// Which build of the per-row kernels this CPU runs: "avx512", "avx2", "baseline" (SSE2 / NEON)
// or "scalar". Every one gives bit-identical results; this is for logs and benchmark labels.
std::string_view SimdImplementation();

struct PerceptionOptions {
  WayPointOptions waypoint;
  WallOptions wall;
  MovementOptions movement;
  // Throws std::invalid_argument naming the field (e.g. "PerceptionOptions.wall.cell_width_px").
  void Validate() const;
};

struct FrameAnalysis {
  WayPointEstimate waypoint;
  WallCells wall_cells;                     // search with FindNearestWall(wall_cells, search)
  std::optional<MovementEstimate> movement; // empty without a previous frame of the same size
};

// Not thread-safe: one analyzer per thread (or per camera). Cheap to move.
class FrameAnalyzer {
 public:
  // Throws std::invalid_argument when options are invalid.
  explicit FrameAnalyzer(const PerceptionOptions& options = {});
  ~FrameAnalyzer();
  FrameAnalyzer(FrameAnalyzer&&) noexcept;
  FrameAnalyzer& operator=(FrameAnalyzer&&) noexcept;
  FrameAnalyzer(const FrameAnalyzer&) = delete;
  FrameAnalyzer& operator=(const FrameAnalyzer&) = delete;

  // current: CV_8UC3 RGB (throws std::invalid_argument otherwise). previous: the same camera's
  // preceding frame, or empty; a previous frame of another size or type gives no movement.
  FrameAnalysis Analyze(const cv::Mat& current, const cv::Mat& previous = cv::Mat());

  const PerceptionOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overwatch::vision
