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

namespace {

// Control characters become spaces and overlong text is cut, so what() stays one line even when
// the offending key itself is a multi-line YAML scalar.
std::string OneLine(const std::string& text, std::size_t max_len) {
  std::string out = text.size() > max_len ? text.substr(0, max_len) + "..." : text;
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return out;
}

}  // namespace

ConfigError::ConfigError(const std::string& file, const std::string& key,
                         const std::string& problem)
    : std::runtime_error(OneLine(file, 300) + ": " + OneLine(key.empty() ? "<document>" : key, 80) +
                         ": " + OneLine(problem, 300)),
      file_(file),
      key_(OneLine(key.empty() ? "<document>" : key, 80)),
      problem_(OneLine(problem, 300)) {}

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
