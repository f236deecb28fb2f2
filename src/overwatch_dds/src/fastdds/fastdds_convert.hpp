#pragma once
// overwatch::msgs structs <-> fastddsgen classes, field by field. ToWire throws
// InvalidSampleError when a bounded string is over its IDL bound (fixed_string would silently
// truncate); FromWire moves strings and sequences out of the wire object.
#include "fastdds_binding.hpp"

namespace overwatch::dds::fastdds {

// clang-format off
void ToWire(const msgs::Time& in, builtin_interfaces::msg::Time& out);
void ToWire(const msgs::Header& in, std_msgs::msg::Header& out);
void ToWire(const msgs::Vector3& in, geometry_msgs::msg::Vector3& out);
void ToWire(const msgs::Point& in, geometry_msgs::msg::Point& out);
void ToWire(const msgs::Quaternion& in, geometry_msgs::msg::Quaternion& out);
void ToWire(const msgs::Pose& in, geometry_msgs::msg::Pose& out);
void ToWire(const msgs::PoseWithCovariance& in, geometry_msgs::msg::PoseWithCovariance& out);
void ToWire(const msgs::Twist& in, geometry_msgs::msg::Twist& out);
void ToWire(const msgs::TwistWithCovariance& in, geometry_msgs::msg::TwistWithCovariance& out);
void ToWire(const msgs::Image& in, sensor_msgs::msg::Image& out);
void ToWire(const msgs::LaserScan& in, sensor_msgs::msg::LaserScan& out);
void ToWire(const msgs::Odometry& in, nav_msgs::msg::Odometry& out);
void ToWire(const msgs::MapMetaData& in, nav_msgs::msg::MapMetaData& out);
void ToWire(const msgs::OccupancyGrid& in, nav_msgs::msg::OccupancyGrid& out);
void ToWire(const msgs::Clock& in, rosgraph_msgs::msg::Clock& out);
void ToWire(const msgs::RobotMessage& in, overwatch_msgs::msg::RobotMessage& out);
void ToWire(const msgs::SonarRing& in, overwatch_msgs::msg::SonarRing& out);
void ToWire(const msgs::CompassHeading& in, overwatch_msgs::msg::CompassHeading& out);
void ToWire(const msgs::PanTiltState& in, overwatch_msgs::msg::PanTiltState& out);
void ToWire(const msgs::PanTiltCommand& in, overwatch_msgs::msg::PanTiltCommand& out);
void ToWire(const msgs::PositionReport& in, overwatch_msgs::msg::PositionReport& out);
void ToWire(const msgs::ObstacleReport& in, overwatch_msgs::msg::ObstacleReport& out);

void FromWire(builtin_interfaces::msg::Time&& in, msgs::Time& out);
void FromWire(std_msgs::msg::Header&& in, msgs::Header& out);
void FromWire(geometry_msgs::msg::Vector3&& in, msgs::Vector3& out);
void FromWire(geometry_msgs::msg::Point&& in, msgs::Point& out);
void FromWire(geometry_msgs::msg::Quaternion&& in, msgs::Quaternion& out);
void FromWire(geometry_msgs::msg::Pose&& in, msgs::Pose& out);
void FromWire(geometry_msgs::msg::PoseWithCovariance&& in, msgs::PoseWithCovariance& out);
void FromWire(geometry_msgs::msg::Twist&& in, msgs::Twist& out);
void FromWire(geometry_msgs::msg::TwistWithCovariance&& in, msgs::TwistWithCovariance& out);
void FromWire(sensor_msgs::msg::Image&& in, msgs::Image& out);
void FromWire(sensor_msgs::msg::LaserScan&& in, msgs::LaserScan& out);
void FromWire(nav_msgs::msg::Odometry&& in, msgs::Odometry& out);
void FromWire(nav_msgs::msg::MapMetaData&& in, msgs::MapMetaData& out);
void FromWire(nav_msgs::msg::OccupancyGrid&& in, msgs::OccupancyGrid& out);
void FromWire(rosgraph_msgs::msg::Clock&& in, msgs::Clock& out);
void FromWire(overwatch_msgs::msg::RobotMessage&& in, msgs::RobotMessage& out);
void FromWire(overwatch_msgs::msg::SonarRing&& in, msgs::SonarRing& out);
void FromWire(overwatch_msgs::msg::CompassHeading&& in, msgs::CompassHeading& out);
void FromWire(overwatch_msgs::msg::PanTiltState&& in, msgs::PanTiltState& out);
void FromWire(overwatch_msgs::msg::PanTiltCommand&& in, msgs::PanTiltCommand& out);
void FromWire(overwatch_msgs::msg::PositionReport&& in, msgs::PositionReport& out);
void FromWire(overwatch_msgs::msg::ObstacleReport&& in, msgs::ObstacleReport& out);
// clang-format on

}  // namespace overwatch::dds::fastdds
