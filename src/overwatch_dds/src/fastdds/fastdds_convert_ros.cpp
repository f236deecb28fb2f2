// Conversions for the ROS 2 standard layouts (builtin_interfaces, std_msgs, geometry_msgs,
// sensor_msgs, nav_msgs, rosgraph_msgs).
#include <utility>

#include "fastdds_convert.hpp"

namespace overwatch::dds::fastdds {

void ToWire(const msgs::Time& in, builtin_interfaces::msg::Time& out) {
  out.sec() = in.sec;
  out.nanosec() = in.nanosec;
}

void ToWire(const msgs::Header& in, std_msgs::msg::Header& out) {
  ToWire(in.stamp, out.stamp());
  out.frame_id() = in.frame_id;
}

void ToWire(const msgs::Vector3& in, geometry_msgs::msg::Vector3& out) {
  out.x() = in.x;
  out.y() = in.y;
  out.z() = in.z;
}

void ToWire(const msgs::Point& in, geometry_msgs::msg::Point& out) {
  out.x() = in.x;
  out.y() = in.y;
  out.z() = in.z;
}

void ToWire(const msgs::Quaternion& in, geometry_msgs::msg::Quaternion& out) {
  out.x() = in.x;
  out.y() = in.y;
  out.z() = in.z;
  out.w() = in.w;
}

void ToWire(const msgs::Pose& in, geometry_msgs::msg::Pose& out) {
  ToWire(in.position, out.position());
  ToWire(in.orientation, out.orientation());
}

void ToWire(const msgs::PoseWithCovariance& in, geometry_msgs::msg::PoseWithCovariance& out) {
  ToWire(in.pose, out.pose());
  out.covariance() = in.covariance;
}

void ToWire(const msgs::Twist& in, geometry_msgs::msg::Twist& out) {
  ToWire(in.linear, out.linear());
  ToWire(in.angular, out.angular());
}

void ToWire(const msgs::TwistWithCovariance& in, geometry_msgs::msg::TwistWithCovariance& out) {
  ToWire(in.twist, out.twist());
  out.covariance() = in.covariance;
}

void ToWire(const msgs::Image& in, sensor_msgs::msg::Image& out) {
  ToWire(in.header, out.header());
  out.height() = in.height;
  out.width() = in.width;
  out.encoding() = in.encoding;
  out.is_bigendian() = in.is_bigendian;
  out.step() = in.step;
  out.data() = in.data;
}

void ToWire(const msgs::LaserScan& in, sensor_msgs::msg::LaserScan& out) {
  ToWire(in.header, out.header());
  out.angle_min() = in.angle_min;
  out.angle_max() = in.angle_max;
  out.angle_increment() = in.angle_increment;
  out.time_increment() = in.time_increment;
  out.scan_time() = in.scan_time;
  out.range_min() = in.range_min;
  out.range_max() = in.range_max;
  out.ranges() = in.ranges;
  out.intensities() = in.intensities;
}

void ToWire(const msgs::Odometry& in, nav_msgs::msg::Odometry& out) {
  ToWire(in.header, out.header());
  out.child_frame_id() = in.child_frame_id;
  ToWire(in.pose, out.pose());
  ToWire(in.twist, out.twist());
}

void ToWire(const msgs::MapMetaData& in, nav_msgs::msg::MapMetaData& out) {
  ToWire(in.map_load_time, out.map_load_time());
  out.resolution() = in.resolution;
  out.width() = in.width;
  out.height() = in.height;
  ToWire(in.origin, out.origin());
}

void ToWire(const msgs::OccupancyGrid& in, nav_msgs::msg::OccupancyGrid& out) {
  ToWire(in.header, out.header());
  ToWire(in.info, out.info());
  out.data() = in.data;
}

void ToWire(const msgs::Clock& in, rosgraph_msgs::msg::Clock& out) { ToWire(in.clock, out.clock()); }

void FromWire(builtin_interfaces::msg::Time&& in, msgs::Time& out) {
  out.sec = in.sec();
  out.nanosec = in.nanosec();
}

void FromWire(std_msgs::msg::Header&& in, msgs::Header& out) {
  FromWire(std::move(in.stamp()), out.stamp);
  out.frame_id = std::move(in.frame_id());
}

void FromWire(geometry_msgs::msg::Vector3&& in, msgs::Vector3& out) {
  out = msgs::Vector3{in.x(), in.y(), in.z()};
}

void FromWire(geometry_msgs::msg::Point&& in, msgs::Point& out) {
  out = msgs::Point{in.x(), in.y(), in.z()};
}

void FromWire(geometry_msgs::msg::Quaternion&& in, msgs::Quaternion& out) {
  out = msgs::Quaternion{in.x(), in.y(), in.z(), in.w()};
}

void FromWire(geometry_msgs::msg::Pose&& in, msgs::Pose& out) {
  FromWire(std::move(in.position()), out.position);
  FromWire(std::move(in.orientation()), out.orientation);
}

void FromWire(geometry_msgs::msg::PoseWithCovariance&& in, msgs::PoseWithCovariance& out) {
  FromWire(std::move(in.pose()), out.pose);
  out.covariance = in.covariance();
}

void FromWire(geometry_msgs::msg::Twist&& in, msgs::Twist& out) {
  FromWire(std::move(in.linear()), out.linear);
  FromWire(std::move(in.angular()), out.angular);
}

void FromWire(geometry_msgs::msg::TwistWithCovariance&& in, msgs::TwistWithCovariance& out) {
  FromWire(std::move(in.twist()), out.twist);
  out.covariance = in.covariance();
}

void FromWire(sensor_msgs::msg::Image&& in, msgs::Image& out) {
  FromWire(std::move(in.header()), out.header);
  out.height = in.height();
  out.width = in.width();
  out.encoding = std::move(in.encoding());
  out.is_bigendian = in.is_bigendian();
  out.step = in.step();
  out.data = std::move(in.data());
}

void FromWire(sensor_msgs::msg::LaserScan&& in, msgs::LaserScan& out) {
  FromWire(std::move(in.header()), out.header);
  out.angle_min = in.angle_min();
  out.angle_max = in.angle_max();
  out.angle_increment = in.angle_increment();
  out.time_increment = in.time_increment();
  out.scan_time = in.scan_time();
  out.range_min = in.range_min();
  out.range_max = in.range_max();
  out.ranges = std::move(in.ranges());
  out.intensities = std::move(in.intensities());
}

void FromWire(nav_msgs::msg::Odometry&& in, msgs::Odometry& out) {
  FromWire(std::move(in.header()), out.header);
  out.child_frame_id = std::move(in.child_frame_id());
  FromWire(std::move(in.pose()), out.pose);
  FromWire(std::move(in.twist()), out.twist);
}

void FromWire(nav_msgs::msg::MapMetaData&& in, msgs::MapMetaData& out) {
  FromWire(std::move(in.map_load_time()), out.map_load_time);
  out.resolution = in.resolution();
  out.width = in.width();
  out.height = in.height();
  FromWire(std::move(in.origin()), out.origin);
}

void FromWire(nav_msgs::msg::OccupancyGrid&& in, msgs::OccupancyGrid& out) {
  FromWire(std::move(in.header()), out.header);
  FromWire(std::move(in.info()), out.info);
  out.data = std::move(in.data());
}

void FromWire(rosgraph_msgs::msg::Clock&& in, msgs::Clock& out) {
  FromWire(std::move(in.clock()), out.clock);
}

}  // namespace overwatch::dds::fastdds
