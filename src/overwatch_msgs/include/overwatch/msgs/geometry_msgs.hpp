#pragma once
// Vendor-neutral mirrors of idl/geometry_msgs (same fields, same order). Metres, radians.
#include <array>

namespace overwatch::msgs {

struct Vector3 {
  double x = 0;
  double y = 0;
  double z = 0;
};

struct Point {
  double x = 0;
  double y = 0;
  double z = 0;
};

struct Quaternion {
  double x = 0;
  double y = 0;
  double z = 0;
  double w = 1;
};

struct Pose {
  Point position;
  Quaternion orientation;
};

using Covariance6 = std::array<double, 36>;  // row-major 6x6

struct PoseWithCovariance {
  Pose pose;
  Covariance6 covariance{};
};

// Body frame (REP-103): linear m/s, angular rad/s.
struct Twist {
  Vector3 linear;
  Vector3 angular;
};

struct TwistWithCovariance {
  Twist twist;
  Covariance6 covariance{};
};

inline bool operator==(const Vector3& a, const Vector3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
inline bool operator==(const Point& a, const Point& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
inline bool operator==(const Quaternion& a, const Quaternion& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
inline bool operator==(const Pose& a, const Pose& b) {
  return a.position == b.position && a.orientation == b.orientation;
}
inline bool operator==(const PoseWithCovariance& a, const PoseWithCovariance& b) {
  return a.pose == b.pose && a.covariance == b.covariance;
}
inline bool operator==(const Twist& a, const Twist& b) {
  return a.linear == b.linear && a.angular == b.angular;
}
inline bool operator==(const TwistWithCovariance& a, const TwistWithCovariance& b) {
  return a.twist == b.twist && a.covariance == b.covariance;
}

}  // namespace overwatch::msgs
