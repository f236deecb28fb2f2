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

namespace {

// p (relative to the sector's apex) lies in the sector around unit axis u with cos(half) = c.
bool InSector(const Eigen::Vector2d& p, const Eigen::Vector2d& u, double cos_half) {
  const double n = p.norm();
  return n == 0 || p.dot(u) >= cos_half * n;
}

void KeepNearer(std::optional<double> t, std::optional<double>* best) {
  if (t && (!*best || *t < **best)) *best = t;
}

}  // namespace

// The part of a segment inside a convex sector is one sub-segment, and the distance to the apex
// is convex along it: its minimum is the segment's nearest point to the apex when that is
// inside, else an end of the sub-segment: an end of ab, or where ab crosses a boundary ray.
std::optional<double> SegmentInSector(const Eigen::Vector2d& origin, double axis_yaw_rad,
                                      double half_rad, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = Direction(axis_yaw_rad);
  const double cos_half = std::cos(half_rad);
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((origin - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const Eigen::Vector2d nearest = a + s * ab - origin;
  if (InSector(nearest, u, cos_half)) return nearest.norm();
  std::optional<double> best;
  for (const Eigen::Vector2d& end : {a, b}) {
    if (InSector(end - origin, u, cos_half)) KeepNearer((end - origin).norm(), &best);
  }
  KeepNearer(RaySegment(origin, Direction(axis_yaw_rad + half_rad), a, b), &best);
  KeepNearer(RaySegment(origin, Direction(axis_yaw_rad - half_rad), a, b), &best);
  return best;
}

// A disk's nearest point to the apex lies toward its centre; when that direction is outside the
// sector, the distance grows monotonically along the circle away from it, so the nearest point
// inside the sector is where a boundary ray enters the disk.
std::optional<double> DiskInSector(const Eigen::Vector2d& origin, double axis_yaw_rad,
                                   double half_rad, const Eigen::Vector2d& center,
                                   double radius) {
  const Eigen::Vector2d oc = center - origin;
  const double d = oc.norm();
  if (d <= radius) return 0.0;
  if (InSector(oc, Direction(axis_yaw_rad), std::cos(half_rad))) return d - radius;
  std::optional<double> best;
  KeepNearer(RayCircle(origin, Direction(axis_yaw_rad + half_rad), center, radius), &best);
  KeepNearer(RayCircle(origin, Direction(axis_yaw_rad - half_rad), center, radius), &best);
  return best;
}

}  // namespace overwatch::sim::geo
