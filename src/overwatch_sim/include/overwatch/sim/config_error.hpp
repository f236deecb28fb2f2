#pragma once
// The typed errors of the simulator's loaders. Both are util::ConfigError (what() is one line,
// "<file>: <key>: <problem>", key being a YAML path such as `robots.r4[1]` or
// `camera.noise_sigma`); catch util::ConfigError for every configuration file.
#include "overwatch/util/config_error.hpp"

namespace overwatch::sim {

class ArenaError : public util::ConfigError {
 public:
  using util::ConfigError::ConfigError;
};

class SimOptionsError : public util::ConfigError {
 public:
  using util::ConfigError::ConfigError;
};

}  // namespace overwatch::sim
