// Conversions for the project's own types (idl/overwatch_msgs).
#include <algorithm>

#include "cyclone_convert.hpp"
#include "cyclone_wire.hpp"

namespace overwatch::dds::cyclone {

namespace {

// The IDL is the source of truth: the plain structs' bounds and numbers must match it.
static_assert(sizeof(overwatch_msgs_msg_RobotMessage::text) == msgs::kMaxTextLength + 1);
static_assert(sizeof(overwatch_msgs_msg_RobotMessage::sender) == msgs::kMaxNameLength + 1);
static_assert(sizeof(overwatch_msgs_msg_PositionReport::robot) == msgs::kMaxNameLength + 1);
static_assert(sizeof(overwatch_msgs_msg_ObstacleReport::robot) == msgs::kMaxNameLength + 1);
static_assert(msgs::kSonarCount == overwatch_msgs_msg_SONAR_COUNT);
static_assert(sizeof(overwatch_msgs_msg_SonarRing::ranges) == msgs::kSonarCount * sizeof(float));
static_assert(sizeof(overwatch_msgs_msg_ObstacleReport::sonar_ranges) ==
              msgs::kSonarCount * sizeof(float));
static_assert(static_cast<int>(msgs::ReportSource::kOdometry) ==
              overwatch_msgs_msg_ReportSource_Constants_ODOMETRY);
static_assert(static_cast<int>(msgs::ReportSource::kGps) ==
              overwatch_msgs_msg_ReportSource_Constants_GPS);
static_assert(static_cast<int>(msgs::ReportSource::kInu) ==
              overwatch_msgs_msg_ReportSource_Constants_INU);
static_assert(static_cast<int>(msgs::ReportSource::kCompass) ==
              overwatch_msgs_msg_ReportSource_Constants_COMPASS);
static_assert(static_cast<int>(msgs::ObstacleSensor::kSonar) ==
              overwatch_msgs_msg_ObstacleReport_Constants_SENSOR_SONAR);
static_assert(static_cast<int>(msgs::ObstacleSensor::kLadar) ==
              overwatch_msgs_msg_ObstacleReport_Constants_SENSOR_LADAR);

}  // namespace

void ToWire(const msgs::RobotMessage& in, overwatch_msgs_msg_RobotMessage& out) {
  wire::CopyBounded(in.sender, out.sender, "RobotMessage.sender");
  wire::CopyBounded(in.text, out.text, "RobotMessage.text");
  out.stamp_ns = in.stamp_ns;
  out.number = in.number;
}

void ToWire(const msgs::SonarRing& in, overwatch_msgs_msg_SonarRing& out) {
  ToWire(in.header, out.header);
  out.field_of_view = in.field_of_view;
  out.min_range = in.min_range;
  out.max_range = in.max_range;
  std::copy(in.ranges.begin(), in.ranges.end(), out.ranges);
}

void ToWire(const msgs::CompassHeading& in, overwatch_msgs_msg_CompassHeading& out) {
  ToWire(in.header, out.header);
  out.yaw = in.yaw;
  out.variance = in.variance;
}

void ToWire(const msgs::PanTiltState& in, overwatch_msgs_msg_PanTiltState& out) {
  ToWire(in.header, out.header);
  out.pan = in.pan;
  out.tilt = in.tilt;
  out.moving = in.moving;
}

void ToWire(const msgs::PanTiltCommand& in, overwatch_msgs_msg_PanTiltCommand& out) {
  ToWire(in.header, out.header);
  out.pan = in.pan;
  out.tilt = in.tilt;
}

void ToWire(const msgs::PositionReport& in, overwatch_msgs_msg_PositionReport& out) {
  ToWire(in.header, out.header);
  wire::CopyBounded(in.robot, out.robot, "PositionReport.robot");
  out.source = static_cast<std::uint16_t>(in.source);
  out.x = in.x;
  out.y = in.y;
  out.yaw = in.yaw;
}

void ToWire(const msgs::ObstacleReport& in, overwatch_msgs_msg_ObstacleReport& out) {
  ToWire(in.header, out.header);
  wire::CopyBounded(in.robot, out.robot, "ObstacleReport.robot");
  out.has_pose = in.has_pose;
  out.source = static_cast<std::uint16_t>(in.source);
  out.x = in.x;
  out.y = in.y;
  out.yaw = in.yaw;
  out.sensor = static_cast<std::uint8_t>(in.sensor);
  std::copy(in.sonar_ranges.begin(), in.sonar_ranges.end(), out.sonar_ranges);
  ToWire(in.scan, out.scan);
}

void FromWire(const overwatch_msgs_msg_RobotMessage& in, msgs::RobotMessage& out) {
  out.sender = wire::CopyBounded(in.sender);
  out.text = wire::CopyBounded(in.text);
  out.stamp_ns = in.stamp_ns;
  out.number = in.number;
}

void FromWire(const overwatch_msgs_msg_SonarRing& in, msgs::SonarRing& out) {
  FromWire(in.header, out.header);
  out.field_of_view = in.field_of_view;
  out.min_range = in.min_range;
  out.max_range = in.max_range;
  std::copy(std::begin(in.ranges), std::end(in.ranges), out.ranges.begin());
}

void FromWire(const overwatch_msgs_msg_CompassHeading& in, msgs::CompassHeading& out) {
  FromWire(in.header, out.header);
  out.yaw = in.yaw;
  out.variance = in.variance;
}

void FromWire(const overwatch_msgs_msg_PanTiltState& in, msgs::PanTiltState& out) {
  FromWire(in.header, out.header);
  out.pan = in.pan;
  out.tilt = in.tilt;
  out.moving = in.moving;
}

void FromWire(const overwatch_msgs_msg_PanTiltCommand& in, msgs::PanTiltCommand& out) {
  FromWire(in.header, out.header);
  out.pan = in.pan;
  out.tilt = in.tilt;
}

void FromWire(const overwatch_msgs_msg_PositionReport& in, msgs::PositionReport& out) {
  FromWire(in.header, out.header);
  out.robot = wire::CopyBounded(in.robot);
  out.source = static_cast<msgs::ReportSource>(in.source);
  out.x = in.x;
  out.y = in.y;
  out.yaw = in.yaw;
}

void FromWire(const overwatch_msgs_msg_ObstacleReport& in, msgs::ObstacleReport& out) {
  FromWire(in.header, out.header);
  out.robot = wire::CopyBounded(in.robot);
  out.has_pose = in.has_pose;
  out.source = static_cast<msgs::ReportSource>(in.source);
  out.x = in.x;
  out.y = in.y;
  out.yaw = in.yaw;
  out.sensor = static_cast<msgs::ObstacleSensor>(in.sensor);
  std::copy(std::begin(in.sonar_ranges), std::end(in.sonar_ranges), out.sonar_ranges.begin());
  FromWire(in.scan, out.scan);
}

}  // namespace overwatch::dds::cyclone
