#pragma once
// What CameraRenderer is built from: one robot's camera calibration (its robot config) together
// with the simulated imperfections (SimOptions::camera). World assembles one per robot.
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/sim_options.hpp"

namespace overwatch::sim {

struct CameraOptions {
  int width_px = 0;
  int height_px = 0;
  double hfov_rad = 0;
  double mount_height_m = 0;
  double noise_sigma = 0;
  double distance_shading_per_m = 0;
  double distance_shading_floor = 1;
};

inline CameraOptions RenderOptions(const robot::CameraConfig& camera,
                                   const CameraSimOptions& imperfections) {
  CameraOptions o;
  o.width_px = camera.width_px;
  o.height_px = camera.height_px;
  o.hfov_rad = camera.hfov_rad;
  o.mount_height_m = camera.mount_height_m;
  o.noise_sigma = imperfections.noise_sigma;
  o.distance_shading_per_m = imperfections.distance_shading_per_m;
  o.distance_shading_floor = imperfections.distance_shading_floor;
  return o;
}

}  // namespace overwatch::sim
