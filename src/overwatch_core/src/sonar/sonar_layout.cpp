#include "overwatch/core/sonar/sonar_layout.hpp"

#include <cassert>

namespace overwatch::sonar {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Body 0.80 m long (x in [-0.40, 0.40]) and 0.55 m wide (y in [-0.275, 0.275]).
// Each side's transducers sit on that side's face; the end ones of a side are angled towards
// the neighbouring face so the cones overlap at the corners. docs/sonar.md tabulates this.
constexpr double kHalfLengthM = 0.40;
constexpr double kHalfWidthM = 0.275;

}  // namespace

const std::array<SonarMount, kNumSonars> kSonarLayout = {{
    {-kHalfLengthM, 0.10, 170 * kDeg, Side::kRear},    // 0
    {-0.30, kHalfWidthM, 120 * kDeg, Side::kLeft},     // 1
    {-0.15, kHalfWidthM, 90 * kDeg, Side::kLeft},      // 2
    {0.00, kHalfWidthM, 90 * kDeg, Side::kLeft},       // 3
    {0.15, kHalfWidthM, 90 * kDeg, Side::kLeft},       // 4
    {0.30, kHalfWidthM, 60 * kDeg, Side::kLeft},       // 5
    {kHalfLengthM, 0.20, 30 * kDeg, Side::kFront},     // 6
    {kHalfLengthM, 0.10, 15 * kDeg, Side::kFront},     // 7
    {kHalfLengthM, 0.00, 0 * kDeg, Side::kFront},      // 8
    {kHalfLengthM, -0.10, -15 * kDeg, Side::kFront},   // 9
    {kHalfLengthM, -0.20, -30 * kDeg, Side::kFront},   // 10
    {0.30, -kHalfWidthM, -60 * kDeg, Side::kRight},    // 11
    {0.15, -kHalfWidthM, -90 * kDeg, Side::kRight},    // 12
    {0.00, -kHalfWidthM, -90 * kDeg, Side::kRight},    // 13
    {-0.15, -kHalfWidthM, -90 * kDeg, Side::kRight},   // 14
    {-0.30, -kHalfWidthM, -120 * kDeg, Side::kRight},  // 15
    {-kHalfLengthM, -0.10, -170 * kDeg, Side::kRear},  // 16
}};

std::string_view to_string(Side s) {
  switch (s) {
    case Side::kFront: return "front";
    case Side::kRear: return "rear";
    case Side::kLeft: return "left";
    case Side::kRight: return "right";
  }
  return "invalid";
}

Side SideOf(int sonar_index) {
  assert(sonar_index >= 0 && sonar_index < kNumSonars);
  return kSonarLayout[static_cast<std::size_t>(sonar_index)].side;
}

}  // namespace overwatch::sonar
