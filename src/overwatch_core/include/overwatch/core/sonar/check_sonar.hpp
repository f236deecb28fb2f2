#pragma once
// CheckSonar (ARL-MR-589 3.2.1): nearest obstacle per side and a proximity verdict.
#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "overwatch/robot/robot_config.hpp"
#include "overwatch/robot/sensors.hpp"

namespace overwatch::sonar {

// Rings are robot::SonarRing (metres by sonar index) with the geometry of the robot's
// robot::SonarLayout. A reading that is not finite, <= 0, below min_valid_m or at/over
// max_range_m means "no echo" and is ignored.

// The seed's SAFE / TooClose{Front,Rear,Left,Right}. A side is too close when its nearest echo
// is strictly closer than safe_distance_m (an echo exactly at the threshold is SAFE). When several
// sides are too close the nearest one is reported; exact ties go front, rear, left, right.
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
  double min_valid_m = 0;          // echo interval; Of(): the robot's layout's range limits
  double max_range_m = 0;
  // The seed's options for a robot's ring: SafeDistance, and the layout's valid echo interval.
  static SonarOptions Of(const robot::SonarLayout& layout);
  // Throws util::OptionError naming the field and its allowed range:
  // 0 <= min_valid_m < max_range_m, 0 < safe_distance_m < max_range_m, all finite.
  void Validate() const;
};

// Minimum distance per side in metres; +infinity when the side has no echo.
struct SideDistances {
  static constexpr double kNoEcho = std::numeric_limits<double>::infinity();
  double front_m = kNoEcho;
  double rear_m = kNoEcho;
  double left_m = kNoEcho;
  double right_m = kNoEcho;
  double Min() const;
  double Of(robot::SonarSide side) const;
};

struct SonarCheck {
  SideDistances nearest;
  Proximity status = Proximity::kSafe;
  // Body-frame direction (radians in (-pi, pi], CCW from forward) that moves away from the
  // obstacles seen: the opposite of the sum of unit vectors from the body origin towards each
  // echo point (mount + range along the beam axis), each weighted by 1 / distance. 0 when nothing
  // is in range or when the echoes balance out (e.g. a corridor of equal width on both sides).
  double best_direction_rad = 0;
};

// True when the reading is an echo under options (see robot::SonarRing).
bool IsEcho(double range_m, const SonarOptions& options);

// The ring's geometry (sides, mounts) is `layout`'s. Precondition for both: options.Validate()
// passes.
SideDistances GroupBySide(const robot::SonarRing& ring, const robot::SonarLayout& layout,
                          const SonarOptions& options);
SonarCheck CheckSonar(const robot::SonarRing& ring, const robot::SonarLayout& layout,
                      const SonarOptions& options);

}  // namespace overwatch::sonar
