#include "overwatch/sim/sim_options.hpp"

#include "overwatch/util/require.hpp"

namespace overwatch::sim {
namespace {

// Throw util::OptionError for <field> (its YAML key) unless value is in (lo, hi] (Open) or
// [lo, hi] (Closed).
void Open(const char* field, double value, double lo, double hi) {
  util::RequireInRange(field, value, util::Range::OpenLow(lo, hi));
}
void Closed(const char* field, double value, double lo, double hi) {
  util::RequireInRange(field, value, util::Range::Closed(lo, hi));
}

}  // namespace

void PhysicsOptions::Validate() const {
  Open("physics.max_substep_s", max_substep_s, 0.0, 0.05);
  Open("physics.contact_margin_m", contact_margin_m, 0.0, 0.05);
}

void SonarSimOptions::Validate() const {
  Closed("sonar.rays_per_cone", rays_per_cone, 1, 32);
  Closed("sonar.noise_sigma_m", noise_sigma_m, 0.0, 1.0);
  Closed("sonar.noise_sigma_fraction", noise_sigma_fraction, 0.0, 0.5);
  Closed("sonar.dropout_probability", dropout_probability, 0.0, 0.999);
}

void CameraSimOptions::Validate() const {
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

void LadarSimOptions::Validate() const { Closed("ladar.noise_sigma_m", noise_sigma_m, 0.0, 1.0); }

void SimOptions::Validate() const {
  physics.Validate();
  sonar.Validate();
  camera.Validate();
  compass.Validate();
  odometry.Validate();
  ladar.Validate();
}

}  // namespace overwatch::sim
