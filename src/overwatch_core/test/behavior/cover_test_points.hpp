// The synthetic scene the cover-choice tests share: the endpoint, the mover's position, and team
// segments built from their ends, the robots that saw them and the nearest range they were seen
// from (every other field as CoverSegment's defaults).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "overwatch/core/map/cover_fusion.hpp"

namespace overwatch::behavior::cover_test {

inline const Eigen::Vector2d kEndpoint(12.0, 4.0);
inline const Eigen::Vector2d kSelf(1.3, 3.2);

// One sighting per robot in `robots`.
inline map::CoverSegment Sighted(Eigen::Vector2d a, Eigen::Vector2d b,
                                 std::vector<std::string> robots, double nearest_range_m) {
  map::CoverSegment s;
  s.a = a;
  s.b = b;
  s.robots = std::move(robots);
  s.sightings = static_cast<int>(s.robots.size());
  s.nearest_range_m = nearest_range_m;
  return s;
}

}  // namespace overwatch::behavior::cover_test
