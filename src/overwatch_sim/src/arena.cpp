#include "overwatch/sim/arena.hpp"

#include <stdexcept>

namespace overwatch::sim {

std::string_view to_string(PathMode mode) {
  switch (mode) {
    case PathMode::kPingPong: return "pingpong";
    case PathMode::kStop: return "stop";
  }
  return "unknown";
}

std::vector<Segment> Arena::BorderWalls() const {
  const Eigen::Vector2d c00(0, 0);
  const Eigen::Vector2d c10(size.x(), 0);
  const Eigen::Vector2d c11(size.x(), size.y());
  const Eigen::Vector2d c01(0, size.y());
  return {{c00, c10}, {c10, c11}, {c11, c01}, {c01, c00}};
}

ConfigError::ConfigError(const std::string& file, const std::string& key,
                         const std::string& problem)
    : std::runtime_error(file + ": " + (key.empty() ? "<document>" : key) + ": " + problem),
      file_(file),
      key_(key.empty() ? "<document>" : key),
      problem_(problem) {}

void ArenaRules::Validate() const {
  if (!(robot_clearance_m > 0 && robot_clearance_m <= 5)) {
    throw std::invalid_argument("ArenaRules.robot_clearance_m must be in (0, 5]");
  }
  if (!(endpoint_tolerance_m > 0 && endpoint_tolerance_m <= 1)) {
    throw std::invalid_argument("ArenaRules.endpoint_tolerance_m must be in (0, 1]");
  }
  if (!(geometry_tolerance_m >= 0 && geometry_tolerance_m <= 0.1)) {
    throw std::invalid_argument("ArenaRules.geometry_tolerance_m must be in [0, 0.1]");
  }
}

}  // namespace overwatch::sim
