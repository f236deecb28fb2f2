#include "overwatch/core/sonar/check_sonar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace overwatch::sonar {
namespace {

// Below this length the weighted sum of echo directions is taken as balanced (no preference).
constexpr double kBalancedNorm = 1e-9;

void RequireFinite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("SonarOptions.") + field + " = " +
                                std::to_string(value) + ": must be finite");
  }
}

double& SideSlot(SideDistances& d, Side side) {
  switch (side) {
    case Side::kFront: return d.front_m;
    case Side::kRear: return d.rear_m;
    case Side::kLeft: return d.left_m;
    case Side::kRight: return d.right_m;
  }
  return d.front_m;  // unreachable: every Side is handled above
}

Proximity TooCloseOn(Side side) {
  switch (side) {
    case Side::kFront: return Proximity::kTooCloseFront;
    case Side::kRear: return Proximity::kTooCloseRear;
    case Side::kLeft: return Proximity::kTooCloseLeft;
    case Side::kRight: return Proximity::kTooCloseRight;
  }
  return Proximity::kSafe;  // unreachable
}

Proximity Classify(const SideDistances& nearest, double safe_distance_m) {
  Proximity status = Proximity::kSafe;
  double closest = safe_distance_m;
  for (Side side : {Side::kFront, Side::kRear, Side::kLeft, Side::kRight}) {
    if (nearest.Of(side) < closest) {
      closest = nearest.Of(side);
      status = TooCloseOn(side);
    }
  }
  return status;
}

double AwayFromEchoes(const SonarRing& ring, const SonarOptions& options) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!IsEcho(ring[i], options)) continue;
    const SonarMount& m = kSonarLayout[i];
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

void SonarOptions::Validate() const {
  RequireFinite(safe_distance_m, "safe_distance_m");
  RequireFinite(min_valid_m, "min_valid_m");
  RequireFinite(max_range_m, "max_range_m");
  if (min_valid_m < 0 || min_valid_m >= max_range_m) {
    throw std::invalid_argument("SonarOptions.min_valid_m = " + std::to_string(min_valid_m) +
                                ": must be in [0, max_range_m = " + std::to_string(max_range_m) +
                                ")");
  }
  if (safe_distance_m <= 0 || safe_distance_m >= max_range_m) {
    throw std::invalid_argument("SonarOptions.safe_distance_m = " +
                                std::to_string(safe_distance_m) +
                                ": must be in (0, max_range_m = " + std::to_string(max_range_m) +
                                ")");
  }
}

double SideDistances::Min() const { return std::min({front_m, rear_m, left_m, right_m}); }

double SideDistances::Of(Side side) const {
  switch (side) {
    case Side::kFront: return front_m;
    case Side::kRear: return rear_m;
    case Side::kLeft: return left_m;
    case Side::kRight: return right_m;
  }
  return kNoEcho;  // unreachable
}

bool IsEcho(double range_m, const SonarOptions& options) {
  return std::isfinite(range_m) && range_m > 0 && range_m >= options.min_valid_m &&
         range_m < options.max_range_m;
}

SideDistances GroupBySide(const SonarRing& ring, const SonarOptions& options) {
  SideDistances nearest;
  for (int i = 0; i < kNumSonars; ++i) {
    const double range = ring[static_cast<std::size_t>(i)];
    if (!IsEcho(range, options)) continue;
    double& slot = SideSlot(nearest, SideOf(i));
    slot = std::min(slot, range);
  }
  return nearest;
}

SonarCheck CheckSonar(const SonarRing& ring, const SonarOptions& options) {
  SonarCheck check;
  check.nearest = GroupBySide(ring, options);
  check.status = Classify(check.nearest, options.safe_distance_m);
  check.best_direction_rad = AwayFromEchoes(ring, options);
  return check;
}

}  // namespace overwatch::sonar
