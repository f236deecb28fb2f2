#include "overwatch/sim/sim_options.hpp"

#include "overwatch/util/option_error.hpp"
#include "overwatch/util/require.hpp"

namespace overwatch::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Throw util::OptionError for <field> (its YAML key) unless value is in (lo, hi] (Open) or
// [lo, hi] (Closed).
void Open(const char* field, double value, double lo, double hi) {
  util::RequireInRange(field, value, util::Range::OpenLow(lo, hi));
}
void Closed(const char* field, double value, double lo, double hi) {
  util::RequireInRange(field, value, util::Range::Closed(lo, hi));
}

}  // namespace

void BaseOptions::Validate() const {
  Open("base.radius_m", radius_m, 0.1, 1.0);
  Open("base.width_m", width_m, 0.1, 2.0);
  Open("base.length_m", length_m, 0.1, 2.0);
  Open("base.height_m", height_m, 0.05, 3.0);
  Open("base.max_speed_mps", max_speed_mps, 0.0, 0.6);
  Open("base.max_yaw_rate_radps", max_yaw_rate_radps, 0.0, 3.0);
  Open("base.max_linear_accel_mps2", max_linear_accel_mps2, 0.0, 10.0);
  Open("base.max_angular_accel_radps2", max_angular_accel_radps2, 0.0, 30.0);
  Open("base.max_substep_s", max_substep_s, 0.0, 0.05);
  Open("base.contact_margin_m", contact_margin_m, 0.0, 0.05);
}

void SonarSimOptions::Validate() const {
  Closed("sonar.rays_per_cone", rays_per_cone, 1, 32);
  Closed("sonar.noise_sigma_m", noise_sigma_m, 0.0, 1.0);
  Closed("sonar.noise_sigma_fraction", noise_sigma_fraction, 0.0, 0.5);
  Closed("sonar.dropout_probability", dropout_probability, 0.0, 0.999);
}

void CameraOptions::Validate() const {
  Closed("camera.width_px", width_px, 16, 4096);
  Closed("camera.height_px", height_px, 16, 4096);
  Open("camera.hfov_rad", hfov_rad, 0.1, 2.6);
  Closed("camera.mount_forward_m", mount_forward_m, -1.0, 1.0);
  Closed("camera.lateral_offset_m", lateral_offset_m, 0.0, 1.0);
  Open("camera.mount_height_m", mount_height_m, 0.0, 3.0);
  Closed("camera.pan_min_rad", pan_min_rad, -kPi, 0.0);
  Closed("camera.pan_max_rad", pan_max_rad, 0.0, kPi);
  Open("camera.pan_rate_radps", pan_rate_radps, 0.0, 20.0);
  Closed("camera.noise_sigma", noise_sigma, 0.0, 40.0);
  Closed("camera.gain_spread", gain_spread, 0.0, 0.5);
  Closed("camera.gain_drift_amplitude", gain_drift_amplitude, 0.0, 0.3);
  Open("camera.gain_drift_period_s", gain_drift_period_s, 0.0, 1e6);
  Closed("camera.distance_shading_per_m", distance_shading_per_m, 0.0, 1.0);
  Closed("camera.distance_shading_floor", distance_shading_floor, 0.05, 1.0);
}

void CompassOptions::Validate() const { Closed("compass.noise_sigma_rad", noise_sigma_rad, 0.0, 0.5); }

void OdometryOptions::Validate() const {
  Closed("odometry.wheel_scale_sigma", wheel_scale_sigma, 0.0, 0.2);
  Closed("odometry.wheel_noise_sigma_mps", wheel_noise_sigma_mps, 0.0, 0.5);
}

void LadarOptions::Validate() const {
  Closed("ladar.beams", beams, 2, 4096);
  Open("ladar.fov_rad", fov_rad, 0.0, 2 * kPi);
  Open("ladar.range_max_m", range_max_m, 0.0, 100.0);
  Closed("ladar.range_min_m", range_min_m, 0.0, range_max_m);
  if (range_min_m >= range_max_m) {
    throw util::OptionError("ladar.range_min_m", util::FormatNumber(range_min_m),
                            "must be < ladar.range_max_m = " + util::FormatNumber(range_max_m));
  }
  Closed("ladar.noise_sigma_m", noise_sigma_m, 0.0, 1.0);
  Closed("ladar.mount_forward_m", mount_forward_m, -1.0, 1.0);
}

void SimOptions::Validate() const {
  base.Validate();
  sonar.Validate();
  camera.Validate();
  compass.Validate();
  odometry.Validate();
  ladar.Validate();
}

}  // namespace overwatch::sim
