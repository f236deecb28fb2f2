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

}  // namespace overwatch::sim::geo
