#include "overwatch/sim/arena.hpp"

#include "overwatch/util/require.hpp"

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

void ArenaRules::Validate() const {
  util::RequireInRange("ArenaRules.robot_clearance_m", robot_clearance_m, util::Range::OpenLow(0, 5));
  util::RequireInRange("ArenaRules.endpoint_tolerance_m", endpoint_tolerance_m,
                       util::Range::OpenLow(0, 1));
  util::RequireInRange("ArenaRules.geometry_tolerance_m", geometry_tolerance_m,
                       util::Range::Closed(0, 0.1));
}

}  // namespace overwatch::sim
