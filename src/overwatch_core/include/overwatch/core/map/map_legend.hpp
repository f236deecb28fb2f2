#pragma once
// A key for the map server's picture: a panel to the right of a RenderSnapshot image naming
// each robot in its track colour, the cell shades, a 1 m scale bar and a caption.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "overwatch/core/map/occupancy_grid.hpp"
#include "overwatch/core/map/shared_map.hpp"

namespace overwatch::map {

// map_rgb: a RenderSnapshot image of `grid` drawn at pixels_per_cell (CV_8UC3 RGB).
// Returns a new image: map_rgb unchanged on the left, the key panel (white, 220 px wide, at
// least as tall as the key) on the right; the result is max(map height, key height) tall.
// tracks: in SharedMap::tracks() order, so that names get the colours RenderSnapshot used.
// caption: one short line (e.g. "sim 42.0 s"), may be empty. cover: add the key of
// DrawCoverSegments (map_snapshot.hpp).
// Throws std::invalid_argument if map_rgb is not CV_8UC3 or pixels_per_cell < 1.
cv::Mat AddMapLegend(const cv::Mat& map_rgb, const OccupancyGrid& grid,
                     const std::vector<RobotTrack>& tracks, int pixels_per_cell,
                     const std::string& caption, bool cover = false);

}  // namespace overwatch::map
