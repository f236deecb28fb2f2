#pragma once
// Camera routines of ARL-MR-589 3.1: KeepEyesOnWaypoint (pan a camera so the endpoint is centred),
// GetWayPointBearing (the absolute bearing to the endpoint) and the START search that sweeps
// both cameras until one of them sees the beacon. Pans are body-relative, + = left, clamped to
// the calibration's range.
#include <Eigen/Core>
#include <array>
#include <optional>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/behavior/world_model.hpp"

namespace overwatch::behavior {

// The pan that puts odometry-frame `target` at the centre of camera `camera`.
double PanToward(const WorldModel& world, const Eigen::Vector2d& target, int camera,
                 const robot::CameraConfig& calibration);

// KeepEyesOnWaypoint: the pan that centres the endpoint estimate; empty before any sighting.
std::optional<double> KeepEyesOnWaypoint(const WorldModel& world, int camera,
                                         const robot::CameraConfig& calibration);

// GetWayPointBearing: absolute (compass) bearing from the robot to the endpoint, radians.
std::optional<double> GetWayPointBearing(const WorldModel& world);

// A fresh frame of `camera` taken with the pan within tolerance of pan_rad.
bool FreshFrameAt(const WorldModel& world, int camera, double pan_rad, double tolerance_rad = 0.03);

// START: both cameras step through their half of the pan range (camera 0 left, camera 1
// right), moving on when each has delivered a frame at its step's pan. The caller stops using
// it once the WorldModel has a sighting.
class BeaconSearch {
 public:
  explicit BeaconSearch(const robot::CameraConfig& calibration);
  // Pans for this tick, advancing the sweep once every camera in `use` has delivered a frame at
  // its step's pan.
  std::array<double, robot::kNumCameras> Step(const WorldModel& world,
                                       const std::array<bool, robot::kNumCameras>& use = {true, true});
  int completed_sweeps() const { return sweeps_; }

 private:
  std::array<double, robot::kNumCameras> PansFor(int step) const;

  robot::CameraConfig calibration_;
  int steps_ = 1;
  int step_ = 0;
  std::array<bool, robot::kNumCameras> seen_{};
  int sweeps_ = 0;
};

}  // namespace overwatch::behavior
