#pragma once
// What is only simulation about the robots and sensors: physics sub-steps and contacts, and
// the imperfections of the sonar ring, pan-tilt cameras, compass, odometry and LADAR (noise,
// dropouts, gain drift). What a robot *is* (base size and limits, camera field of view, image
// size and mounting, sonar layout, LADAR geometry) is its robot config
// (overwatch/robot/robot_config.hpp), not here.
// Units: metres, seconds, radians; image noise in 8-bit levels.
// Each struct's Validate() throws util::OptionError naming the field (its YAML key, e.g.
// `camera.noise_sigma`) and its allowed range.
#include <cstdint>
#include <string>

#include "overwatch/sim/config_error.hpp"

namespace overwatch::sim {

struct PhysicsOptions {
  double max_substep_s = 0.01;          // physics sub-step; (0, 0.05]
  double contact_margin_m = 0.002;      // contact ends when clearance exceeds radius + this;
                                        // (0, 0.05]
  void Validate() const;
};

// Sonar ring imperfections (the geometry is the robot config's sonar layout).
struct SonarSimOptions {
  // true: the nearest point of anything inside the cone (a wall end seen edge-on included);
  // false: rays_per_cone rays across the beam width, nearest hit wins (the model before
  // 2026-12-18, kept for comparison: a thin thing between two rays is not seen).
  bool exact_cone = true;
  int rays_per_cone = 5;                // [1, 32]; used only without exact_cone
  double noise_sigma_m = 0.01;          // Gaussian range noise: sigma_m + sigma_fraction * range
  double noise_sigma_fraction = 0.01;
  double dropout_probability = 0.02;    // per reading: no echo (+inf); [0, 1)
  void Validate() const;
};

// Imperfections of both pan-tilt cameras (their calibration is the robot config's).
struct CameraSimOptions {
  double noise_sigma = 3.0;             // per-channel Gaussian noise, 8-bit levels; [0, 40]
  double gain_spread = 0.08;            // per-run, per-camera gain drawn in 1 +- spread; [0, 0.5]
  double gain_drift_amplitude = 0.04;   // slow sinusoidal gain drift; [0, 0.3]
  double gain_drift_period_s = 40.0;    // (0, 1e6]
  double distance_shading_per_m = 0.04; // brightness / (1 + k * distance); [0, 1]
  double distance_shading_floor = 0.6;  // ...but never below this factor; [0.05, 1]
  void Validate() const;
};

struct CompassOptions {
  double noise_sigma_rad = 0.02;        // white Gaussian, no drift; [0, 0.5]
  void Validate() const;
};

// Odometry integrates wheel speeds that carry a per-run scale error and white noise.
struct OdometryOptions {
  double wheel_scale_sigma = 0.01;      // per-run scale error per wheel; [0, 0.2]
  double wheel_noise_sigma_mps = 0.01;  // per sub-step noise on each wheel speed; [0, 0.5]
  void Validate() const;
};

// LADAR imperfections (whether one is fitted, and its geometry, is the robot config's).
struct LadarSimOptions {
  double noise_sigma_m = 0.01;          // [0, 1]
  void Validate() const;
};

struct SimOptions {
  PhysicsOptions physics;
  SonarSimOptions sonar;
  CameraSimOptions camera;
  CompassOptions compass;
  OdometryOptions odometry;
  LadarSimOptions ladar;
  void Validate() const;                // all of the above
};

// Options from YAML: a map of sections (physics, sonar, camera, compass, odometry, ladar), each
// a map of the field names above, e.g. `camera: {noise_sigma: 0}`. Fields left out keep their
// value in `defaults`. Unknown sections or fields, wrong types, and values that Validate()
// rejects throw SimOptionsError ("<file>: camera.noise_sigma: must be in [0, 40], got 50").
SimOptions LoadSimOptions(const std::string& path, const SimOptions& defaults = {});
SimOptions ParseSimOptionsText(const std::string& yaml_text, const std::string& source,
                               const SimOptions& defaults = {});

}  // namespace overwatch::sim
