#pragma once
// Small planar geometry kernels for the simulator (world frame, metres, radians).
#include <cmath>
#include <optional>

#include <Eigen/Core>

namespace overwatch::sim::geo {

inline constexpr double kPi = 3.14159265358979323846;

double WrapAngle(double rad);  // to (-pi, pi]
Eigen::Vector2d Direction(double yaw_rad);
// Rotates a body-frame offset by yaw and adds it to origin.
Eigen::Vector2d BodyToWorld(const Eigen::Vector2d& origin, double yaw_rad,
                            const Eigen::Vector2d& body_offset);

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

// Ray origin + t * dir (dir unit length) against segment ab. Returns t > 0 of the hit and,
// through u, where along ab it hit (0 at a, 1 at b). Inline: the renderer's inner loop.
inline std::optional<double> RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 double* u = nullptr) {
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

// Ray against the circle's boundary: the first t > 0 where it enters; nullopt when it misses or
// the origin is inside the circle.
inline std::optional<double> RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                const Eigen::Vector2d& center, double radius) {
  const Eigen::Vector2d oc = origin - center;
  const double c = oc.squaredNorm() - radius * radius;
  if (c <= 0) return std::nullopt;  // inside
  const double b = oc.dot(dir);
  const double disc = b * b - c;
  if (b >= 0 || disc < 0) return std::nullopt;
  return -b - std::sqrt(disc);
}

// A sonar cone as a sector: the directions within half_rad (in (0, pi/2)) of axis_yaw_rad, seen
// from origin. The distance from origin to the nearest point of segment ab (or of the disk) that
// lies in the sector, boundary included; nullopt when no part of it does. Unlike a fan of rays,
// a thin thing anywhere in the cone is found, however narrow it looks (a wall end seen edge-on).
// A disk that contains origin is at distance 0.
std::optional<double> SegmentInSector(const Eigen::Vector2d& origin, double axis_yaw_rad,
                                      double half_rad, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b);
std::optional<double> DiskInSector(const Eigen::Vector2d& origin, double axis_yaw_rad,
                                   double half_rad, const Eigen::Vector2d& center,
                                   double radius);

}  // namespace overwatch::sim::geo
