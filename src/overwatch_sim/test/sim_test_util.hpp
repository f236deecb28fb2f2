#pragma once
// Shared fixtures for the World tests: small arenas built from YAML text, noise-free options,
// the shipped ATRV-Jr robot config.
#include <string>

#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/sim_options.hpp"

namespace overwatch::sim::test {

// config/robots/atrv_jr.yaml, loaded once.
inline const robot::RobotConfig& AtrvJr() {
  static const robot::RobotConfig config = robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  return config;
}

// A 6 m x 4 m room, beacon on the east wall at (5.95, 2.0), robots as given, extra YAML appended.
inline Arena Room(const std::string& robots_yaml, const std::string& extra = "cover: []\n") {
  return ParseArenaText("name: room\nsize: [6.0, 4.0]\n"
                        "endpoint: {at: [5.95, 2.0], facing_deg: 180, width: 0.6, squares: 4}\n"
                        "robots:\n" + robots_yaml + extra,
                        "room");
}

// Every random imperfection switched off, so expected values are exact.
inline SimOptions Ideal() {
  SimOptions o;
  o.sonar.noise_sigma_m = 0;
  o.sonar.noise_sigma_fraction = 0;
  o.sonar.dropout_probability = 0;
  o.camera.noise_sigma = 0;
  o.camera.gain_spread = 0;
  o.camera.gain_drift_amplitude = 0;
  o.compass.noise_sigma_rad = 0;
  o.odometry.wheel_scale_sigma = 0;
  o.odometry.wheel_noise_sigma_mps = 0;
  o.ladar.noise_sigma_m = 0;
  return o;
}

}  // namespace overwatch::sim::test
