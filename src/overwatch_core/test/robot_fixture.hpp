#pragma once
// The calibration the core's tests give their robots: the shipped ATRV-Jr robot config
// (config/robots/atrv_jr.yaml), loaded once. In namespace overwatch so that every test
// namespace finds it unqualified.
#include "overwatch/robot/robot_config.hpp"

namespace overwatch {

inline const robot::RobotConfig& AtrvJrConfig() {
  static const robot::RobotConfig config = robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  return config;
}

}  // namespace overwatch
