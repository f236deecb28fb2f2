#pragma once
// Which idlc C struct carries each overwatch::msgs topic type, and its topic descriptor.
#include "geometry_msgs/msg/Twist.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "overwatch_msgs/msg/CompassHeading.h"
#include "overwatch_msgs/msg/ObstacleReport.h"
#include "overwatch_msgs/msg/PanTiltCommand.h"
#include "overwatch_msgs/msg/PanTiltState.h"
#include "overwatch_msgs/msg/PositionReport.h"
#include "overwatch_msgs/msg/ReportSource.h"
#include "overwatch_msgs/msg/RobotMessage.h"
#include "overwatch_msgs/msg/SonarRing.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "sensor_msgs/msg/Image.h"
#include "sensor_msgs/msg/LaserScan.h"

#include "overwatch/msgs/all.hpp"

namespace overwatch::dds::cyclone {

template <class T>
struct Binding;

template <class W, const dds_topic_descriptor_t& D>
struct BindingOf {
  using Wire = W;
  static const dds_topic_descriptor_t& Descriptor() { return D; }
};

// clang-format off
template <> struct Binding<msgs::Image> : BindingOf<sensor_msgs_msg_Image, sensor_msgs_msg_Image_desc> {};
template <> struct Binding<msgs::LaserScan> : BindingOf<sensor_msgs_msg_LaserScan, sensor_msgs_msg_LaserScan_desc> {};
template <> struct Binding<msgs::Odometry> : BindingOf<nav_msgs_msg_Odometry, nav_msgs_msg_Odometry_desc> {};
template <> struct Binding<msgs::OccupancyGrid> : BindingOf<nav_msgs_msg_OccupancyGrid, nav_msgs_msg_OccupancyGrid_desc> {};
template <> struct Binding<msgs::Clock> : BindingOf<rosgraph_msgs_msg_Clock, rosgraph_msgs_msg_Clock_desc> {};
template <> struct Binding<msgs::Twist> : BindingOf<geometry_msgs_msg_Twist, geometry_msgs_msg_Twist_desc> {};
template <> struct Binding<msgs::RobotMessage> : BindingOf<overwatch_msgs_msg_RobotMessage, overwatch_msgs_msg_RobotMessage_desc> {};
template <> struct Binding<msgs::SonarRing> : BindingOf<overwatch_msgs_msg_SonarRing, overwatch_msgs_msg_SonarRing_desc> {};
template <> struct Binding<msgs::CompassHeading> : BindingOf<overwatch_msgs_msg_CompassHeading, overwatch_msgs_msg_CompassHeading_desc> {};
template <> struct Binding<msgs::PanTiltState> : BindingOf<overwatch_msgs_msg_PanTiltState, overwatch_msgs_msg_PanTiltState_desc> {};
template <> struct Binding<msgs::PanTiltCommand> : BindingOf<overwatch_msgs_msg_PanTiltCommand, overwatch_msgs_msg_PanTiltCommand_desc> {};
template <> struct Binding<msgs::PositionReport> : BindingOf<overwatch_msgs_msg_PositionReport, overwatch_msgs_msg_PositionReport_desc> {};
template <> struct Binding<msgs::ObstacleReport> : BindingOf<overwatch_msgs_msg_ObstacleReport, overwatch_msgs_msg_ObstacleReport_desc> {};
// clang-format on

}  // namespace overwatch::dds::cyclone
