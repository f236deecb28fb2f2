#include "overwatch/core/behavior/endpoint_tracker.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace overwatch::behavior {

EndpointTracker::EndpointTracker(const EndpointTrackerOptions& options) : options_(options) {}

Eigen::Matrix2d EndpointTracker::SightingCovariance(double bearing_rad, double range_m,
                                                    bool clipped) const {
  const Eigen::Vector2d along(std::cos(bearing_rad), std::sin(bearing_rad));
  const Eigen::Vector2d across(-along.y(), along.x());
  const double sr = clipped
                        ? options_.clipped_range_sigma_m
                        : options_.range_sigma_fraction * range_m + options_.range_sigma_floor_m;
  const double st = options_.bearing_sigma_rad * range_m + 0.02;
  return sr * sr * along * along.transpose() + st * st * across * across.transpose();
}

bool EndpointTracker::Observe(const Eigen::Vector2d& from, double bearing_rad, double range_m,
                              bool range_is_upper_bound) {
  const Eigen::Vector2d z =
      from + range_m * Eigen::Vector2d(std::cos(bearing_rad), std::sin(bearing_rad));
  const Eigen::Matrix2d r = SightingCovariance(bearing_rad, range_m, range_is_upper_bound);
  ++sightings_;
  if (!initialized_) {
    initialized_ = true;
    mean_ = z;
    cov_ = r;
    return true;
  }
  const Eigen::Matrix2d s = cov_ + r;
  const Eigen::Vector2d innovation = z - mean_;
  const double gate = options_.gate_sigma * options_.gate_sigma;
  if (innovation.dot(s.inverse() * innovation) > gate) return Reject(z, r);
  rejections_ = 0;
  const Eigen::Matrix2d gain = cov_ * s.inverse();
  mean_ += gain * innovation;
  cov_ = (Eigen::Matrix2d::Identity() - gain) * cov_;
  return true;
}

bool EndpointTracker::Reject(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) {
  const Eigen::Vector2d d = z - candidate_;
  const double gate = options_.gate_sigma * options_.gate_sigma;
  const bool agrees = rejections_ > 0 && d.dot((candidate_cov_ + r).inverse() * d) <= gate;
  rejections_ = agrees ? rejections_ + 1 : 1;
  candidate_ = z;
  candidate_cov_ = r;
  if (rejections_ <= options_.max_rejections) return false;
  mean_ = z;  // persistent, self-consistent disagreement: the old estimate is the one that is off
  cov_ = r;
  rejections_ = 0;
  return true;
}

bool EndpointTracker::Seed(const Eigen::Vector2d& mean, double sigma_m) {
  if (sightings_ > 0) return false;
  initialized_ = true;
  mean_ = mean;
  cov_ = sigma_m * sigma_m * Eigen::Matrix2d::Identity();
  return true;
}

void EndpointTracker::Predict(double distance_m) {
  if (!initialized_ || distance_m <= 0) return;
  const double k = options_.drift_sigma_per_sqrt_m;
  cov_ += k * k * distance_m * Eigen::Matrix2d::Identity();
}

std::optional<Eigen::Vector2d> EndpointTracker::position() const {
  if (!initialized_) return std::nullopt;
  return mean_;
}

double EndpointTracker::sigma_m() const {
  if (!initialized_) return std::numeric_limits<double>::infinity();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov_);
  return std::sqrt(std::max(0.0, solver.eigenvalues().maxCoeff()));
}

}  // namespace overwatch::behavior
