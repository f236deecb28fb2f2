#include "geometry2d.hpp"

#include <algorithm>
#include <cmath>

namespace overwatch::sim::geo {

double WrapAngle(double rad) {
  double wrapped = std::remainder(rad, 2.0 * kPi);  // [-pi, pi]
  return wrapped <= -kPi ? wrapped + 2.0 * kPi : wrapped;
}

Eigen::Vector2d Direction(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

Eigen::Vector2d BodyToWorld(const Eigen::Vector2d& origin, double yaw_rad,
                            const Eigen::Vector2d& body_offset) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  return origin + Eigen::Vector2d(c * body_offset.x() - s * body_offset.y(),
                                  s * body_offset.x() + c * body_offset.y());
}

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

std::optional<double> RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 double* u) {
  const Eigen::Vector2d ab = b - a;
  const double denom = dir.x() * ab.y() - dir.y() * ab.x();  // cross(dir, ab)
  if (std::abs(denom) < 1e-12) return std::nullopt;           // parallel
  const Eigen::Vector2d ao = a - origin;
  const double t = (ao.x() * ab.y() - ao.y() * ab.x()) / denom;
  const double s = (ao.x() * dir.y() - ao.y() * dir.x()) / denom;
  if (t <= 1e-9 || s < 0.0 || s > 1.0) return std::nullopt;
  if (u != nullptr) *u = s;
  return t;
}

std::optional<double> RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                const Eigen::Vector2d& center, double radius) {
  const Eigen::Vector2d oc = origin - center;
  const double c = oc.squaredNorm() - radius * radius;
  if (c <= 0) return std::nullopt;  // inside
  const double b = oc.dot(dir);
  const double disc = b * b - c;
  if (b >= 0 || disc < 0) return std::nullopt;
  return -b - std::sqrt(disc);
}

}  // namespace overwatch::sim::geo
