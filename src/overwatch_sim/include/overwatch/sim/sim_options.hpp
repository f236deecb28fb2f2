#pragma once
// Everything about the simulated robots and sensors that is not the room: the ATRV-Jr-like
// base, the sonar ring's imperfections, the pan-tilt cameras, compass, odometry and LADAR.
// Units: metres, seconds, radians; image noise in 8-bit levels. Body frame: x forward, y left.
// Each struct's Validate() throws util::OptionError naming the field (its YAML key, e.g.
// `camera.hfov_rad`) and its allowed range.
#include <cstdint>
#include <string>

#include "overwatch/sim/config_error.hpp"

namespace overwatch::sim {

// Skid-steer base (ATRV-Jr: about 0.55 m wide, 0.8 m long).
struct BaseOptions {
  double radius_m = 0.40;               // collision circle; (0.1, 1.0]
  double width_m = 0.55;                // track width used by the wheel/odometry model
  double length_m = 0.80;
  double height_m = 0.55;               // how tall other robots see it
  double max_speed_mps = 0.5;           // |v| limit; (0, 0.6] (0.6 leaves room for DANGER)
  double max_yaw_rate_radps = 1.2;      // |w| limit; (0, 3]
  double max_linear_accel_mps2 = 1.0;   // (0, 10]
  double max_angular_accel_radps2 = 3.0;// (0, 30]
  double max_substep_s = 0.01;          // physics sub-step; (0, 0.05]
  double contact_margin_m = 0.002;      // contact ends when clearance exceeds radius + this
  void Validate() const;
};

// Sonar ring imperfections (geometry comes from sonar::kSonarLayout and its beam constants).
struct SonarSimOptions {
  int rays_per_cone = 5;                // rays across the beam width, nearest hit wins; [1, 32]
  double noise_sigma_m = 0.01;          // Gaussian range noise: sigma_m + sigma_fraction * range
  double noise_sigma_fraction = 0.01;
  double dropout_probability = 0.02;    // per reading: no echo (+inf); [0, 1)
  void Validate() const;
};

// The two pan-tilt cameras (0 = left, 1 = right). Tilt is fixed level.
struct CameraOptions {
  int width_px = 320;                   // [16, 4096]
  int height_px = 240;                  // [16, 4096]
  double hfov_rad = 1.0472;             // 60 deg; (0.1, 2.6]
  double mount_forward_m = 0.25;        // both cameras, body x
  double lateral_offset_m = 0.10;       // left at +y, right at -y; [0, 1]
  double mount_height_m = 0.50;         // above the floor; (0, wall height) checked by World
  double pan_min_rad = -2.8;            // + = left; [-pi, 0]
  double pan_max_rad = 2.8;             // [0, pi]
  double pan_rate_radps = 2.0;          // slew rate toward the commanded pan; (0, 20]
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

// Single-line LADAR, sensor_msgs/LaserScan semantics, mounted level at body (forward_m, 0).
struct LadarOptions {
  bool enabled = true;                  // false: Ladar() returns a scan with no ranges
  int beams = 181;                      // [2, 4096]
  double fov_rad = 3.14159265358979;    // beams span [-fov/2, +fov/2]; (0, 2 pi]
  double range_max_m = 8.0;             // (0, 100]
  double range_min_m = 0.05;            // [0, range_max)
  double noise_sigma_m = 0.01;          // [0, 1]
  double mount_forward_m = 0.20;
  void Validate() const;
};

struct SimOptions {
  BaseOptions base;
  SonarSimOptions sonar;
  CameraOptions camera;
  CompassOptions compass;
  OdometryOptions odometry;
  LadarOptions ladar;
  void Validate() const;                // all of the above
};

// Options from YAML: a map of sections (base, sonar, camera, compass, odometry, ladar), each a
// map of the field names above, e.g. `camera: {width_px: 640, height_px: 480}`. Fields left out
// keep their value in `defaults`. Unknown sections or fields, wrong types, and values that
// Validate() rejects throw SimOptionsError ("<file>: camera.hfov_rad: must be in (0.1, 2.6], got 3").
SimOptions LoadSimOptions(const std::string& path, const SimOptions& defaults = {});
SimOptions ParseSimOptionsText(const std::string& yaml_text, const std::string& source,
                               const SimOptions& defaults = {});

}  // namespace overwatch::sim
