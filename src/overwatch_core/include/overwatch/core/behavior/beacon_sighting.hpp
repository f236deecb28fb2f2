#pragma once
// GetWayPointBearing's measurement step (ARL-MR-589 3.1.4, 3.1.5) plus a range estimate: the
// beacon found by FindWayPoint in one frame, its camera-frame angle and its distance from its
// apparent size. The panel is a square of known side standing vertically, so its apparent
// HEIGHT does not shrink when it is seen obliquely; its width does.
#include <optional>

#include <opencv2/core.hpp>

#include "overwatch/core/vision/waypoint.hpp"

namespace overwatch::behavior {

struct BeaconSighting {
  double x_px = 0;            // image column of the panel's centre
  double angle_rad = 0;       // camera-frame angle of that column (+ = left)
  double depth_m = 0;         // perpendicular depth from the apparent height
  double range_m = 0;         // depth_m / cos(angle_rad): distance from the camera
  bool size_clipped = false;  // the panel touches the image's top or bottom edge: depth_m is an
                              // upper bound only
  int height_px = 0;
};

// rgb: CV_8UC3 RGB. Empty when FindWayPoint does not report the beacon.
std::optional<BeaconSighting> SightBeacon(const cv::Mat& rgb, double hfov_rad,
                                          double beacon_side_m,
                                          const vision::WayPointOptions& options = {});

}  // namespace overwatch::behavior
