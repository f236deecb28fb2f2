#pragma once
// A log-odds occupancy grid: the storage under the shared map (ARL-MR-589 2.2).
//
// Frame: the world frame (REP-103, metres). Cell (cx, cy) covers x in [origin_x + cx * res,
// origin_x + (cx + 1) * res) and likewise y; cx grows with x (east), cy with y (north). Storage
// is row-major with row = cy, so it is laid out exactly as nav_msgs/OccupancyGrid data
// (index = cx + cy * width, cell (0, 0) at the origin). Images rendered from it are flipped so
// north is up (see map_snapshot.hpp).
//
// Each cell holds the log-odds l = ln(p / (1 - p)) of being occupied, 0 (p = 0.5) initially,
// and a flag saying whether any observation ever touched it; a never-observed cell is unknown.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace overwatch::map {

struct GridOptions {
  double resolution_m = 0.05;  // cell edge
  double origin_x_m = -10.0;   // world position of the outer corner of cell (0, 0)
  double origin_y_m = -10.0;
  int width_cells = 400;       // along world x
  int height_cells = 400;      // along world y
  double hit_log_odds = 0.85;  // added per observation "occupied", ln(0.7 / 0.3)
  double miss_log_odds = -0.4; // added per observation "free", ln(0.4 / 0.6)
  double min_log_odds = -2.0;  // clamp, p ~ 0.12
  double max_log_odds = 3.5;   // clamp, p ~ 0.97
  // Throws std::invalid_argument naming the field and its allowed range: resolution_m in
  // [0.001, 100], origins finite, width/height in [1, 20000] with at most 16 777 216 cells,
  // hit_log_odds > 0, miss_log_odds < 0, min_log_odds < 0 < max_log_odds, all finite.
  void Validate() const;
};

class OccupancyGrid {
 public:
  // Throws std::invalid_argument when options are invalid.
  explicit OccupancyGrid(const GridOptions& options);
  // Value semantics: a copy owns its own cells (cv::Mat alone would share them).
  OccupancyGrid(const OccupancyGrid& other);
  OccupancyGrid& operator=(const OccupancyGrid& other);
  OccupancyGrid(OccupancyGrid&&) noexcept = default;
  OccupancyGrid& operator=(OccupancyGrid&&) noexcept = default;
  ~OccupancyGrid() = default;

  const GridOptions& options() const { return options_; }
  int width() const { return options_.width_cells; }
  int height() const { return options_.height_cells; }
  cv::Rect bounds() const { return {0, 0, width(), height()}; }

  // The cell containing a world point; nullopt outside the grid (or not finite).
  std::optional<cv::Point> CellOf(const Eigen::Vector2d& world_m) const;
  // World position of a cell's centre.
  Eigen::Vector2d CentreOf(cv::Point cell) const;
  // Continuous grid coordinates in cells, cell centres at integers (OpenCV pixel convention).
  cv::Point2d ToGridCoords(const Eigen::Vector2d& world_m) const;

  // Precondition for the three: bounds().contains(cell).
  bool IsKnown(cv::Point cell) const;
  double LogOdds(cv::Point cell) const;
  double Probability(cv::Point cell) const;  // 1 / (1 + exp(-l)); 0.5 for unknown cells

  // One observation over the cells of roi (precondition: bounds() contains roi). free_mask and
  // hit_mask are CV_8UC1 of roi.size(); a non-zero hit adds hit_log_odds, a non-zero free where
  // there is no hit adds miss_log_odds, then the touched cells are clamped to
  // [min_log_odds, max_log_odds] and become known. Each cell changes at most once per call.
  void Update(const cv::Rect& roi, const cv::Mat& free_mask, const cv::Mat& hit_mask);

  // nav_msgs/OccupancyGrid data: width * height values, row-major from cell (0, 0); -1 for
  // unknown, otherwise 100 * p rounded (within 1 of round(100 p); exact at the clamps), in
  // [0, 100].
  std::vector<std::int8_t> ToOccupancyData() const;

  // CV_32FC1 log-odds and CV_8UC1 known flags (0 / 255), height x width, row = cy. Views owned
  // by the grid, valid while it lives; they change with each Update.
  const cv::Mat& log_odds() const { return log_odds_; }
  const cv::Mat& known() const { return known_; }

 private:
  GridOptions options_;
  cv::Mat log_odds_;
  cv::Mat known_;
};

}  // namespace overwatch::map
