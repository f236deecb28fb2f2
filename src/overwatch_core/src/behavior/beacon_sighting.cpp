#include "overwatch/core/behavior/beacon_sighting.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/behavior/camera_geometry.hpp"
#include "overwatch/core/vision/blob.hpp"

namespace overwatch::behavior {
namespace {

// Wider than high by this much: the panel's height is partly hidden (the widest it can look is
// square, plus a pixel of rounding on small boxes).
constexpr double kOccludedAspect = 1.2;

// Bounding box of the red-or-blue blob containing `seed` (the panel: its squares touch, so red
// and blue together form one solid square). Empty when the seed is not on such a pixel and no
// blob pixel lies within search_px of it.
std::optional<cv::Rect> PanelBox(const cv::Mat& rgb, cv::Point seed, int search_px,
                                 const vision::ColorOptions& color) {
  const cv::Rect window(seed.x - search_px, seed.y - search_px, 2 * search_px + 1,
                        2 * search_px + 1);
  return vision::RedBlueBlobNear(rgb, window, color);
}

}  // namespace

std::optional<BeaconSighting> SightBeacon(const cv::Mat& rgb, double hfov_rad, double beacon_side_m,
                                          const vision::WayPointOptions& options) {
  const vision::WayPointEstimate estimate = vision::FindWayPoint(rgb, options);
  if (!estimate.found()) return std::nullopt;
  const cv::Point seed(static_cast<int>(std::lround(estimate.best_bin.x)),
                       static_cast<int>(std::lround(estimate.best_bin.y)));
  const int search_px = vision::ScalePx(options.bin_px, rgb.size());
  const std::optional<cv::Rect> box = PanelBox(rgb, seed, search_px, options.color);
  if (!box || box->height < 2) return std::nullopt;
  BeaconSighting sighting;
  sighting.x_px = box->x + 0.5 * box->width - 0.5;
  sighting.angle_rad = ColumnAngle(sighting.x_px, rgb.cols, hfov_rad);
  sighting.height_px = box->height;
  sighting.width_px = box->width;
  const bool cut = box->x <= 0 || box->y <= 0 || box->x + box->width >= rgb.cols ||
                   box->y + box->height >= rgb.rows;
  const bool hidden_below_or_above = box->width > kOccludedAspect * box->height + 1;
  sighting.size_clipped = cut || hidden_below_or_above;
  const int size_px = std::max(box->width, box->height);
  sighting.depth_m = beacon_side_m * FocalPx(rgb.cols, hfov_rad) / size_px;
  sighting.range_m = sighting.depth_m / std::cos(sighting.angle_rad);
  return sighting;
}

}  // namespace overwatch::behavior
