// Time, Eigen, planar pose/twist and odometry conversions (conversions.hpp).
#include <cmath>
#include <utility>

#include "overwatch/dds/conversions.hpp"

namespace overwatch::dds {

namespace {
constexpr std::int64_t kNsPerS = 1'000'000'000;
}

msgs::Time ToTime(std::int64_t stamp_ns) {
  std::int64_t sec = stamp_ns / kNsPerS;
  std::int64_t nsec = stamp_ns % kNsPerS;
  if (nsec < 0) {
    nsec += kNsPerS;
    --sec;
  }
  return msgs::Time{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(nsec)};
}

std::int64_t ToNanoseconds(const msgs::Time& time) {
  return static_cast<std::int64_t>(time.sec) * kNsPerS + time.nanosec;
}

msgs::Header MakeHeader(std::int64_t stamp_ns, std::string frame_id) {
  return msgs::Header{ToTime(stamp_ns), std::move(frame_id)};
}

msgs::Clock ToClock(std::int64_t now_ns) { return msgs::Clock{ToTime(now_ns)}; }

Eigen::Vector3d ToEigen(const msgs::Point& p) { return {p.x, p.y, p.z}; }
Eigen::Vector3d ToEigen(const msgs::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond ToEigen(const msgs::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
msgs::Point ToPointMsg(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
msgs::Vector3 ToVector3Msg(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
msgs::Quaternion ToQuaternionMsg(const Eigen::Quaterniond& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}

msgs::Quaternion YawToQuaternion(double yaw_rad) {
  return ToQuaternionMsg(Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())));
}

double QuaternionToYaw(const msgs::Quaternion& q) {
  // Heading of the rotated x axis, projected on the xy plane.
  const Eigen::Vector3d x_axis = ToEigen(q).normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x_axis.y(), x_axis.x());
}

msgs::Pose ToMsg(const Pose2D& pose) {
  return msgs::Pose{msgs::Point{pose.x_m, pose.y_m, 0}, YawToQuaternion(pose.yaw_rad)};
}

Pose2D ToCore(const msgs::Pose& pose) {
  return Pose2D{pose.position.x, pose.position.y, QuaternionToYaw(pose.orientation)};
}

msgs::Twist ToMsg(const Twist2D& twist) {
  return msgs::Twist{msgs::Vector3{twist.linear_mps, 0, 0},
                     msgs::Vector3{0, 0, twist.angular_radps}};
}

Twist2D ToCore(const msgs::Twist& twist) {
  return Twist2D{twist.linear.x, twist.angular.z};
}

msgs::Odometry ToMsg(const Odometry2D& odometry, const msgs::Header& header,
                     std::string body_frame) {
  msgs::Odometry out;
  out.header = header;
  out.child_frame_id = std::move(body_frame);
  out.pose.pose = ToMsg(odometry.pose);
  out.twist.twist = ToMsg(odometry.velocity);
  return out;
}

Odometry2D ToCore(const msgs::Odometry& odometry) {
  return Odometry2D{ToCore(odometry.pose.pose), ToCore(odometry.twist.twist)};
}

}  // namespace overwatch::dds
