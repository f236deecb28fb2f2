#pragma once
// The ATRV-Jr's ring of 17 sonars, as used by CheckSonar (ARL-MR-589 3.2.1).
//
// Robot body frame (REP-103): x forward, y left, angles CCW from forward, metres and radians.
// Numbering runs clockwise seen from above, starting at the rear:
//   0 rear (left of centre), 1-5 left side, 6-10 front, 11-15 right side, 16 rear (right).
// The sim renders this geometry and docs/sonar.md tabulates it; both read kSonarLayout.
#include <array>
#include <cstdint>
#include <string_view>

namespace overwatch::sonar {

inline constexpr int kNumSonars = 17;

enum class Side : std::uint8_t { kFront, kRear, kLeft, kRight };
std::string_view to_string(Side s);

struct SonarMount {
  double x_m;        // mount position, body frame
  double y_m;
  double yaw_rad;    // beam axis, body frame
  Side side;
};

// The layout table (defined in sonar_layout.cpp).
extern const std::array<SonarMount, kNumSonars> kSonarLayout;

inline constexpr double kBeamWidthRad = 0.4363;  // 25 degrees full cone, Polaroid-class
inline constexpr double kMinRangeM = 0.15;
inline constexpr double kMaxRangeM = 5.0;

Side SideOf(int sonar_index);  // precondition: 0 <= index < kNumSonars

}  // namespace overwatch::sonar
