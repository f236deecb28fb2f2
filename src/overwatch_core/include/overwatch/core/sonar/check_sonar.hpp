#pragma once
// CheckSonar (ARL-MR-589 3.2.1): nearest obstacle per side and a proximity verdict.
#include <array>
#include <cstdint>
#include <string_view>

#include "overwatch/core/sonar/sonar_layout.hpp"

namespace overwatch::sonar {

// One set of ranges in metres, indexed by sonar number. A reading that is not finite, <= 0, below
// min_valid_m or at/over max_range_m means "no echo" and is ignored.
using SonarRing = std::array<double, kNumSonars>;

// The seed's SAFE / TooClose{Front,Rear,Left,Right}. When several sides are too close the
// nearest one is reported.
enum class Proximity : std::uint8_t {
  kSafe,
  kTooCloseFront,
  kTooCloseRear,
  kTooCloseLeft,
  kTooCloseRight,
};
std::string_view to_string(Proximity p);

struct SonarOptions {
  double safe_distance_m = 0.381;  // the seed's SafeDistance, 15 in
  double min_valid_m = kMinRangeM;
  double max_range_m = kMaxRangeM;
  void Validate() const;
};

// Minimum distance per side in metres; +infinity when the side has no echo.
struct SideDistances {
  double front_m;
  double rear_m;
  double left_m;
  double right_m;
  double Min() const;
  double Of(Side side) const;
};

struct SonarCheck {
  SideDistances nearest;
  Proximity status = Proximity::kSafe;
  // Body-frame direction (radians, CCW from forward) that moves away from the obstacles seen:
  // the opposite of the range-weighted sum of the echo bearings. 0 when nothing is in range.
  double best_direction_rad = 0;
};

SideDistances GroupBySide(const SonarRing& ring, const SonarOptions& options = {});
SonarCheck CheckSonar(const SonarRing& ring, const SonarOptions& options = {});

}  // namespace overwatch::sonar
