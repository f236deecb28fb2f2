#pragma once
// overwatch::msgs structs <-> idlc C structs, field by field.
//
// ToWire fills a C struct that BORROWS from the input: its strings and sequences point into
// `in` and are never freed by Cyclone (_release false),
// and stay valid while `in` lives unchanged: exactly one dds_write. It throws
// InvalidSampleError when a bounded string is over its IDL bound.
// FromWire copies out of a (loaned) C struct.
#include "cyclone_binding.hpp"

namespace overwatch::dds::cyclone {

// clang-format off
void ToWire(const msgs::Time& in, builtin_interfaces_msg_Time& out);
void ToWire(const msgs::Header& in, std_msgs_msg_Header& out);
void ToWire(const msgs::Vector3& in, geometry_msgs_msg_Vector3& out);
void ToWire(const msgs::Point& in, geometry_msgs_msg_Point& out);
void ToWire(const msgs::Quaternion& in, geometry_msgs_msg_Quaternion& out);
void ToWire(const msgs::Pose& in, geometry_msgs_msg_Pose& out);
void ToWire(const msgs::PoseWithCovariance& in, geometry_msgs_msg_PoseWithCovariance& out);
void ToWire(const msgs::Twist& in, geometry_msgs_msg_Twist& out);
void ToWire(const msgs::TwistWithCovariance& in, geometry_msgs_msg_TwistWithCovariance& out);
void ToWire(const msgs::MapMetaData& in, nav_msgs_msg_MapMetaData& out);
void ToWire(const msgs::Image& in, sensor_msgs_msg_Image& out);
void ToWire(const msgs::LaserScan& in, sensor_msgs_msg_LaserScan& out);
void ToWire(const msgs::Odometry& in, nav_msgs_msg_Odometry& out);
void ToWire(const msgs::OccupancyGrid& in, nav_msgs_msg_OccupancyGrid& out);
void ToWire(const msgs::Clock& in, rosgraph_msgs_msg_Clock& out);
void ToWire(const msgs::RobotMessage& in, overwatch_msgs_msg_RobotMessage& out);
void ToWire(const msgs::SonarRing& in, overwatch_msgs_msg_SonarRing& out);
void ToWire(const msgs::CompassHeading& in, overwatch_msgs_msg_CompassHeading& out);
void ToWire(const msgs::PanTiltState& in, overwatch_msgs_msg_PanTiltState& out);
void ToWire(const msgs::PanTiltCommand& in, overwatch_msgs_msg_PanTiltCommand& out);
void ToWire(const msgs::PositionReport& in, overwatch_msgs_msg_PositionReport& out);
void ToWire(const msgs::ObstacleReport& in, overwatch_msgs_msg_ObstacleReport& out);

void FromWire(const builtin_interfaces_msg_Time& in, msgs::Time& out);
void FromWire(const std_msgs_msg_Header& in, msgs::Header& out);
void FromWire(const geometry_msgs_msg_Vector3& in, msgs::Vector3& out);
void FromWire(const geometry_msgs_msg_Point& in, msgs::Point& out);
void FromWire(const geometry_msgs_msg_Quaternion& in, msgs::Quaternion& out);
void FromWire(const geometry_msgs_msg_Pose& in, msgs::Pose& out);
void FromWire(const geometry_msgs_msg_PoseWithCovariance& in, msgs::PoseWithCovariance& out);
void FromWire(const geometry_msgs_msg_Twist& in, msgs::Twist& out);
void FromWire(const geometry_msgs_msg_TwistWithCovariance& in, msgs::TwistWithCovariance& out);
void FromWire(const sensor_msgs_msg_Image& in, msgs::Image& out);
void FromWire(const sensor_msgs_msg_LaserScan& in, msgs::LaserScan& out);
void FromWire(const nav_msgs_msg_Odometry& in, msgs::Odometry& out);
void FromWire(const nav_msgs_msg_MapMetaData& in, msgs::MapMetaData& out);
void FromWire(const nav_msgs_msg_OccupancyGrid& in, msgs::OccupancyGrid& out);
void FromWire(const rosgraph_msgs_msg_Clock& in, msgs::Clock& out);
void FromWire(const overwatch_msgs_msg_RobotMessage& in, msgs::RobotMessage& out);
void FromWire(const overwatch_msgs_msg_SonarRing& in, msgs::SonarRing& out);
void FromWire(const overwatch_msgs_msg_CompassHeading& in, msgs::CompassHeading& out);
void FromWire(const overwatch_msgs_msg_PanTiltState& in, msgs::PanTiltState& out);
void FromWire(const overwatch_msgs_msg_PanTiltCommand& in, msgs::PanTiltCommand& out);
void FromWire(const overwatch_msgs_msg_PositionReport& in, msgs::PositionReport& out);
void FromWire(const overwatch_msgs_msg_ObstacleReport& in, msgs::ObstacleReport& out);
// clang-format on

}  // namespace overwatch::dds::cyclone
