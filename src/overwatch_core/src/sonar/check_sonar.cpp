#include "overwatch/core/sonar/check_sonar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "overwatch/util/option_error.hpp"
#include "overwatch/util/require.hpp"

namespace overwatch::sonar {
namespace {

// Below this length the weighted sum of echo directions is taken as balanced (no preference).
constexpr double kBalancedNorm = 1e-9;

using robot::SonarSide;

void RequireFinite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw util::OptionError(std::string("SonarOptions.") + field, util::FormatNumber(value),
                            "must be finite");
  }
}

double& SideSlot(SideDistances& d, SonarSide side) {
  switch (side) {
    case SonarSide::kFront: return d.front_m;
    case SonarSide::kRear: return d.rear_m;
    case SonarSide::kLeft: return d.left_m;
    case SonarSide::kRight: return d.right_m;
  }
  return d.front_m;  // unreachable: every side is handled above
}

Proximity TooCloseOn(SonarSide side) {
  switch (side) {
    case SonarSide::kFront: return Proximity::kTooCloseFront;
    case SonarSide::kRear: return Proximity::kTooCloseRear;
    case SonarSide::kLeft: return Proximity::kTooCloseLeft;
    case SonarSide::kRight: return Proximity::kTooCloseRight;
  }
  return Proximity::kSafe;  // unreachable
}

Proximity Classify(const SideDistances& nearest, double safe_distance_m) {
  Proximity status = Proximity::kSafe;
  double closest = safe_distance_m;
  for (SonarSide side : {SonarSide::kFront, SonarSide::kRear, SonarSide::kLeft, SonarSide::kRight}) {
    if (nearest.Of(side) < closest) {
      closest = nearest.Of(side);
      status = TooCloseOn(side);
    }
  }
  return status;
}

double AwayFromEchoes(const robot::SonarRing& ring, const robot::SonarLayout& layout,
                      const SonarOptions& options) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!IsEcho(ring[i], options)) continue;
    const robot::SonarMount& m = layout.mounts[i];
    const Eigen::Vector2d beam(std::cos(m.yaw_rad), std::sin(m.yaw_rad));
    const Eigen::Vector2d echo = Eigen::Vector2d(m.x_m, m.y_m) + ring[i] * beam;
    const double distance = echo.norm();
    if (distance > 0) sum += echo / (distance * distance);  // unit vector weighted by 1/distance
  }
  if (sum.norm() < kBalancedNorm) return 0;
  return std::atan2(-sum.y(), -sum.x());
}

}  // namespace

std::string_view to_string(Proximity p) {
  switch (p) {
    case Proximity::kSafe: return "SAFE";
    case Proximity::kTooCloseFront: return "TooCloseFront";
    case Proximity::kTooCloseRear: return "TooCloseRear";
    case Proximity::kTooCloseLeft: return "TooCloseLeft";
    case Proximity::kTooCloseRight: return "TooCloseRight";
  }
  return "invalid";
}

SonarOptions SonarOptions::Of(const robot::SonarLayout& layout) {
  SonarOptions options;
  options.min_valid_m = layout.min_range_m;
  options.max_range_m = layout.max_range_m;
  return options;
}

void SonarOptions::Validate() const {
  RequireFinite(safe_distance_m, "safe_distance_m");
  RequireFinite(min_valid_m, "min_valid_m");
  RequireFinite(max_range_m, "max_range_m");
  if (min_valid_m < 0 || min_valid_m >= max_range_m) {
    throw util::OptionError("SonarOptions.min_valid_m", util::FormatNumber(min_valid_m),
                            "must be in [0, max_range_m = " + util::FormatNumber(max_range_m) +
                                ")");
  }
  if (safe_distance_m <= 0 || safe_distance_m >= max_range_m) {
    throw util::OptionError("SonarOptions.safe_distance_m", util::FormatNumber(safe_distance_m),
                            "must be in (0, max_range_m = " + util::FormatNumber(max_range_m) +
                                ")");
  }
}

double SideDistances::Min() const { return std::min({front_m, rear_m, left_m, right_m}); }

double SideDistances::Of(SonarSide side) const {
  switch (side) {
    case SonarSide::kFront: return front_m;
    case SonarSide::kRear: return rear_m;
    case SonarSide::kLeft: return left_m;
    case SonarSide::kRight: return right_m;
  }
  return kNoEcho;  // unreachable
}

bool IsEcho(double range_m, const SonarOptions& options) {
  return std::isfinite(range_m) && range_m > 0 && range_m >= options.min_valid_m &&
         range_m < options.max_range_m;
}

SideDistances GroupBySide(const robot::SonarRing& ring, const robot::SonarLayout& layout,
                          const SonarOptions& options) {
  SideDistances nearest;
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const double range = ring[static_cast<std::size_t>(i)];
    if (!IsEcho(range, options)) continue;
    double& slot = SideSlot(nearest, layout.SideOf(i));
    slot = std::min(slot, range);
  }
  return nearest;
}

SonarCheck CheckSonar(const robot::SonarRing& ring, const robot::SonarLayout& layout,
                      const SonarOptions& options) {
  SonarCheck check;
  check.nearest = GroupBySide(ring, layout, options);
  check.status = Classify(check.nearest, options.safe_distance_m);
  check.best_direction_rad = AwayFromEchoes(ring, layout, options);
  return check;
}

}  // namespace overwatch::sonar
