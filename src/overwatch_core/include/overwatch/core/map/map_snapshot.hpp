#pragma once
// The map server's picture: the grid with each robot's tracks, as an RGB image, and a PNG
// writer for it.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/core/map/occupancy_grid.hpp"
#include "overwatch/core/map/shared_map.hpp"

namespace overwatch::map {

struct SnapshotOptions {
  int pixels_per_cell = 2;  // the image is (height * ppc) x (width * ppc)
  int track_thickness_px = 2;
  bool draw_robots = true;  // a circle and heading tick at each robot's current pose
  // Throws std::invalid_argument naming the field: pixels_per_cell in [1, 16],
  // track_thickness_px in [1, 16].
  void Validate() const;
};

// Cell shades: unknown cells are kUnknownRgb (light steel blue, so no grey level is ambiguous);
// known cells are grey, linear in log-odds from white at min_log_odds (surely free) to black at
// max_log_odds (surely occupied); p = 0.5 is grey 162 with the default clamps.
inline const cv::Vec3b kUnknownRgb{176, 196, 222};

// RGB colour of the robot at index i of SharedMap::tracks() (i modulo the palette size).
cv::Vec3b TrackColour(std::size_t robot_index);

// CV_8UC3 RGB, north up (world +y towards image row 0), x to the right. Paths: odometry and INU
// as lines (INU thinner), GPS as dots, in the robot's colour; robots drawn at their current pose.
// Throws std::invalid_argument when options are invalid.
cv::Mat RenderSnapshot(const OccupancyGrid& grid, const std::vector<RobotTrack>& tracks,
                       const SnapshotOptions& options = {});
cv::Mat RenderSnapshot(const SharedMap& map, const SnapshotOptions& options = {});

// Fused cover (cover_fusion.hpp) over a RenderSnapshot image of `grid` drawn at
// pixels_per_cell: each segment a thick kCoverRgb line outlined in black, a cut end marked by
// an open circle. Segments outside the grid are clipped.
inline const cv::Vec3b kCoverRgb{255, 200, 0};
void DrawCoverSegments(cv::Mat& rgb, const OccupancyGrid& grid,
                       const std::vector<CoverSegment>& segments, int pixels_per_cell);

// Raised when a snapshot cannot be written; what() names the path.
class SnapshotWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes an RGB CV_8UC3 image as PNG (cv::imwrite, converted to OpenCV's BGR order) to path,
// which must end in ".png" and be in an existing directory. Throws SnapshotWriteError otherwise
// or when the write fails.
void WriteSnapshotPng(const std::string& path, const cv::Mat& rgb);

}  // namespace overwatch::map
