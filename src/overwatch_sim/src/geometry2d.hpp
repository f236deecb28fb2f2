#pragma once
// Small planar geometry kernels for the simulator (world frame, metres, radians).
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
// through u, where along ab it hit (0 at a, 1 at b).
std::optional<double> RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 double* u = nullptr);

// Ray against the circle's boundary: the first t > 0 where it enters; nullopt when it misses or
// the origin is inside the circle.
std::optional<double> RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                const Eigen::Vector2d& center, double radius);

}  // namespace overwatch::sim::geo
