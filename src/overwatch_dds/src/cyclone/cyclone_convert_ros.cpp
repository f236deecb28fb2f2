// Conversions for the ROS 2 standard layouts (builtin_interfaces, std_msgs, geometry_msgs,
// sensor_msgs, nav_msgs, rosgraph_msgs).
#include <algorithm>

#include "cyclone_convert.hpp"
#include "cyclone_wire.hpp"

namespace overwatch::dds::cyclone {

void ToWire(const msgs::Time& in, builtin_interfaces_msg_Time& out) {
  out.sec = in.sec;
  out.nanosec = in.nanosec;
}

void ToWire(const msgs::Header& in, std_msgs_msg_Header& out) {
  ToWire(in.stamp, out.stamp);
  out.frame_id = wire::Borrow(in.frame_id);
}

void ToWire(const msgs::Vector3& in, geometry_msgs_msg_Vector3& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
}

void ToWire(const msgs::Point& in, geometry_msgs_msg_Point& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
}

void ToWire(const msgs::Quaternion& in, geometry_msgs_msg_Quaternion& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
  out.w = in.w;
}

void ToWire(const msgs::Pose& in, geometry_msgs_msg_Pose& out) {
  ToWire(in.position, out.position);
  ToWire(in.orientation, out.orientation);
}

void ToWire(const msgs::PoseWithCovariance& in, geometry_msgs_msg_PoseWithCovariance& out) {
  ToWire(in.pose, out.pose);
  std::copy(in.covariance.begin(), in.covariance.end(), out.covariance);
}

void ToWire(const msgs::Twist& in, geometry_msgs_msg_Twist& out) {
  ToWire(in.linear, out.linear);
  ToWire(in.angular, out.angular);
}

void ToWire(const msgs::TwistWithCovariance& in, geometry_msgs_msg_TwistWithCovariance& out) {
  ToWire(in.twist, out.twist);
  std::copy(in.covariance.begin(), in.covariance.end(), out.covariance);
}

void ToWire(const msgs::MapMetaData& in, nav_msgs_msg_MapMetaData& out) {
  ToWire(in.map_load_time, out.map_load_time);
  out.resolution = in.resolution;
  out.width = in.width;
  out.height = in.height;
  ToWire(in.origin, out.origin);
}

void ToWire(const msgs::Image& in, sensor_msgs_msg_Image& out) {
  ToWire(in.header, out.header);
  out.height = in.height;
  out.width = in.width;
  out.encoding = wire::Borrow(in.encoding);
  out.is_bigendian = in.is_bigendian;
  out.step = in.step;
  wire::Borrow(in.data, out.data);
}

void ToWire(const msgs::LaserScan& in, sensor_msgs_msg_LaserScan& out) {
  ToWire(in.header, out.header);
  out.angle_min = in.angle_min;
  out.angle_max = in.angle_max;
  out.angle_increment = in.angle_increment;
  out.time_increment = in.time_increment;
  out.scan_time = in.scan_time;
  out.range_min = in.range_min;
  out.range_max = in.range_max;
  wire::Borrow(in.ranges, out.ranges);
  wire::Borrow(in.intensities, out.intensities);
}

void ToWire(const msgs::Odometry& in, nav_msgs_msg_Odometry& out) {
  ToWire(in.header, out.header);
  out.child_frame_id = wire::Borrow(in.child_frame_id);
  ToWire(in.pose, out.pose);
  ToWire(in.twist, out.twist);
}

void ToWire(const msgs::OccupancyGrid& in, nav_msgs_msg_OccupancyGrid& out) {
  ToWire(in.header, out.header);
  ToWire(in.info, out.info);
  wire::Borrow(in.data, out.data);
}

void ToWire(const msgs::Clock& in, rosgraph_msgs_msg_Clock& out) {
  ToWire(in.clock, out.clock);
}

void FromWire(const builtin_interfaces_msg_Time& in, msgs::Time& out) {
  out.sec = in.sec;
  out.nanosec = in.nanosec;
}

void FromWire(const std_msgs_msg_Header& in, msgs::Header& out) {
  FromWire(in.stamp, out.stamp);
  out.frame_id = wire::Copy(in.frame_id);
}

void FromWire(const geometry_msgs_msg_Vector3& in, msgs::Vector3& out) {
  out = msgs::Vector3{in.x, in.y, in.z};
}

void FromWire(const geometry_msgs_msg_Point& in, msgs::Point& out) {
  out = msgs::Point{in.x, in.y, in.z};
}

void FromWire(const geometry_msgs_msg_Quaternion& in, msgs::Quaternion& out) {
  out = msgs::Quaternion{in.x, in.y, in.z, in.w};
}

void FromWire(const geometry_msgs_msg_Pose& in, msgs::Pose& out) {
  FromWire(in.position, out.position);
  FromWire(in.orientation, out.orientation);
}

void FromWire(const geometry_msgs_msg_PoseWithCovariance& in, msgs::PoseWithCovariance& out) {
  FromWire(in.pose, out.pose);
  std::copy(std::begin(in.covariance), std::end(in.covariance), out.covariance.begin());
}

void FromWire(const geometry_msgs_msg_Twist& in, msgs::Twist& out) {
  FromWire(in.linear, out.linear);
  FromWire(in.angular, out.angular);
}

void FromWire(const geometry_msgs_msg_TwistWithCovariance& in, msgs::TwistWithCovariance& out) {
  FromWire(in.twist, out.twist);
  std::copy(std::begin(in.covariance), std::end(in.covariance), out.covariance.begin());
}

void FromWire(const sensor_msgs_msg_Image& in, msgs::Image& out) {
  FromWire(in.header, out.header);
  out.height = in.height;
  out.width = in.width;
  out.encoding = wire::Copy(in.encoding);
  out.is_bigendian = in.is_bigendian;
  out.step = in.step;
  wire::Copy(in.data, out.data);
}

void FromWire(const sensor_msgs_msg_LaserScan& in, msgs::LaserScan& out) {
  FromWire(in.header, out.header);
  out.angle_min = in.angle_min;
  out.angle_max = in.angle_max;
  out.angle_increment = in.angle_increment;
  out.time_increment = in.time_increment;
  out.scan_time = in.scan_time;
  out.range_min = in.range_min;
  out.range_max = in.range_max;
  wire::Copy(in.ranges, out.ranges);
  wire::Copy(in.intensities, out.intensities);
}

void FromWire(const nav_msgs_msg_Odometry& in, msgs::Odometry& out) {
  FromWire(in.header, out.header);
  out.child_frame_id = wire::Copy(in.child_frame_id);
  FromWire(in.pose, out.pose);
  FromWire(in.twist, out.twist);
}

void FromWire(const nav_msgs_msg_MapMetaData& in, msgs::MapMetaData& out) {
  FromWire(in.map_load_time, out.map_load_time);
  out.resolution = in.resolution;
  out.width = in.width;
  out.height = in.height;
  FromWire(in.origin, out.origin);
}

void FromWire(const nav_msgs_msg_OccupancyGrid& in, msgs::OccupancyGrid& out) {
  FromWire(in.header, out.header);
  FromWire(in.info, out.info);
  wire::Copy(in.data, out.data);
}

void FromWire(const rosgraph_msgs_msg_Clock& in, msgs::Clock& out) {
  FromWire(in.clock, out.clock);
}

}  // namespace overwatch::dds::cyclone
