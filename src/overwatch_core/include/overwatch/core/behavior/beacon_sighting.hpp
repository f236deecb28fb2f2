#pragma once
// GetWayPointBearing's measurement step (ARL-MR-589 3.1.4, 3.1.5) plus a range estimate: the
// beacon found by FindWayPoint in one frame, its camera-frame angle and its distance from its
// apparent size. The panel is a square of known side standing vertically: seen obliquely its
// width shrinks, and something in front of it (a robot, a wall's end) shrinks its height or
// width, but nothing makes it look bigger. So the larger of the two is the size, and a box that
// is cut by the image border or clearly wider than high gives only an upper bound on the range.
#include <opencv2/core.hpp>
#include <optional>

#include "overwatch/core/vision/waypoint.hpp"

namespace overwatch::behavior {

struct BeaconSighting {
  double x_px = 0;            // image column of the panel's centre
  double angle_rad = 0;       // camera-frame angle of that column (+ = left)
  double depth_m = 0;         // perpendicular depth from the apparent height
  double range_m = 0;         // depth_m / cos(angle_rad): distance from the camera
  bool size_clipped = false;  // cut by the image border or partly hidden: depth_m (and range_m)
                              // are upper bounds only
  int height_px = 0;
  int width_px = 0;
};

// rgb: CV_8UC3 RGB. Empty when FindWayPoint does not report the beacon.
std::optional<BeaconSighting> SightBeacon(const cv::Mat& rgb, double hfov_rad, double beacon_side_m,
                                          const vision::WayPointOptions& options = {});

}  // namespace overwatch::behavior
