#pragma once
// Which fastddsgen class carries each overwatch::msgs topic type: Binding<T>::Wire is the
// generated class, Binding<T>::PubSub its TopicDataType (type name pkg::msg::dds_::Name_).
#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "overwatch_msgs/msg/CompassHeadingPubSubTypes.h"
#include "overwatch_msgs/msg/ObstacleReportPubSubTypes.h"
#include "overwatch_msgs/msg/PanTiltCommandPubSubTypes.h"
#include "overwatch_msgs/msg/PanTiltStatePubSubTypes.h"
#include "overwatch_msgs/msg/PositionReportPubSubTypes.h"
#include "overwatch_msgs/msg/RobotMessagePubSubTypes.h"
#include "overwatch_msgs/msg/SonarRingPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"

#include "overwatch/msgs/all.hpp"

namespace overwatch::dds::fastdds {

template <class T>
struct Binding;

template <class W, class P>
struct BindingOf {
  using Wire = W;
  using PubSub = P;
};

// clang-format off
template <> struct Binding<msgs::Image> : BindingOf<sensor_msgs::msg::Image, sensor_msgs::msg::ImagePubSubType> {};
template <> struct Binding<msgs::LaserScan> : BindingOf<sensor_msgs::msg::LaserScan, sensor_msgs::msg::LaserScanPubSubType> {};
template <> struct Binding<msgs::Odometry> : BindingOf<nav_msgs::msg::Odometry, nav_msgs::msg::OdometryPubSubType> {};
template <> struct Binding<msgs::OccupancyGrid> : BindingOf<nav_msgs::msg::OccupancyGrid, nav_msgs::msg::OccupancyGridPubSubType> {};
template <> struct Binding<msgs::Clock> : BindingOf<rosgraph_msgs::msg::Clock, rosgraph_msgs::msg::ClockPubSubType> {};
template <> struct Binding<msgs::Twist> : BindingOf<geometry_msgs::msg::Twist, geometry_msgs::msg::TwistPubSubType> {};
template <> struct Binding<msgs::RobotMessage> : BindingOf<overwatch_msgs::msg::RobotMessage, overwatch_msgs::msg::RobotMessagePubSubType> {};
template <> struct Binding<msgs::SonarRing> : BindingOf<overwatch_msgs::msg::SonarRing, overwatch_msgs::msg::SonarRingPubSubType> {};
template <> struct Binding<msgs::CompassHeading> : BindingOf<overwatch_msgs::msg::CompassHeading, overwatch_msgs::msg::CompassHeadingPubSubType> {};
template <> struct Binding<msgs::PanTiltState> : BindingOf<overwatch_msgs::msg::PanTiltState, overwatch_msgs::msg::PanTiltStatePubSubType> {};
template <> struct Binding<msgs::PanTiltCommand> : BindingOf<overwatch_msgs::msg::PanTiltCommand, overwatch_msgs::msg::PanTiltCommandPubSubType> {};
template <> struct Binding<msgs::PositionReport> : BindingOf<overwatch_msgs::msg::PositionReport, overwatch_msgs::msg::PositionReportPubSubType> {};
template <> struct Binding<msgs::ObstacleReport> : BindingOf<overwatch_msgs::msg::ObstacleReport, overwatch_msgs::msg::ObstacleReportPubSubType> {};
// clang-format on

}  // namespace overwatch::dds::fastdds
