// Conversions for the project's own types (idl/overwatch_msgs).
#include <string>
#include <utility>

#include "fastdds_convert.hpp"
#include "overwatch/dds/errors.hpp"

namespace overwatch::dds::fastdds {

namespace {

namespace wire = overwatch_msgs::msg;

// The IDL is the source of truth: the plain structs' bounds and numbers must match it.
static_assert(msgs::kMaxTextLength ==
              std::decay_t<decltype(wire::RobotMessage().text())>::max_size);
static_assert(msgs::kMaxNameLength ==
              std::decay_t<decltype(wire::RobotMessage().sender())>::max_size);
static_assert(msgs::kSonarCount == wire::SONAR_COUNT);
static_assert(msgs::kSonarCount == std::tuple_size_v<std::decay_t<
                                       decltype(wire::SonarRing().ranges())>>);
static_assert(static_cast<std::uint16_t>(msgs::ReportSource::kOdometry) ==
              wire::ReportSource_Constants::ODOMETRY);
static_assert(static_cast<std::uint16_t>(msgs::ReportSource::kGps) ==
              wire::ReportSource_Constants::GPS);
static_assert(static_cast<std::uint16_t>(msgs::ReportSource::kInu) ==
              wire::ReportSource_Constants::INU);
static_assert(static_cast<std::uint16_t>(msgs::ReportSource::kCompass) ==
              wire::ReportSource_Constants::COMPASS);
static_assert(static_cast<std::uint8_t>(msgs::ObstacleSensor::kSonar) ==
              wire::ObstacleReport_Constants::SENSOR_SONAR);
static_assert(static_cast<std::uint8_t>(msgs::ObstacleSensor::kLadar) ==
              wire::ObstacleReport_Constants::SENSOR_LADAR);

template <std::size_t N>
void CopyBounded(const std::string& in, eprosima::fastrtps::fixed_string<N>& out,
                 const char* field) {
  if (in.size() > N) {
    throw InvalidSampleError(std::string(field) + ": " + std::to_string(in.size()) +
                             " characters, at most " + std::to_string(N));
  }
  out = in;
}

}  // namespace

void ToWire(const msgs::RobotMessage& in, wire::RobotMessage& out) {
  CopyBounded(in.sender, out.sender(), "RobotMessage.sender");
  CopyBounded(in.text, out.text(), "RobotMessage.text");
  out.stamp_ns() = in.stamp_ns;
  out.number() = in.number;
}

void ToWire(const msgs::SonarRing& in, wire::SonarRing& out) {
  ToWire(in.header, out.header());
  out.field_of_view() = in.field_of_view;
  out.min_range() = in.min_range;
  out.max_range() = in.max_range;
  out.ranges() = in.ranges;
}

void ToWire(const msgs::CompassHeading& in, wire::CompassHeading& out) {
  ToWire(in.header, out.header());
  out.yaw() = in.yaw;
  out.variance() = in.variance;
}

void ToWire(const msgs::PanTiltState& in, wire::PanTiltState& out) {
  ToWire(in.header, out.header());
  out.pan() = in.pan;
  out.tilt() = in.tilt;
  out.moving() = in.moving;
}

void ToWire(const msgs::PanTiltCommand& in, wire::PanTiltCommand& out) {
  ToWire(in.header, out.header());
  out.pan() = in.pan;
  out.tilt() = in.tilt;
}

void ToWire(const msgs::PositionReport& in, wire::PositionReport& out) {
  ToWire(in.header, out.header());
  CopyBounded(in.robot, out.robot(), "PositionReport.robot");
  out.source() = static_cast<std::uint16_t>(in.source);
  out.x() = in.x;
  out.y() = in.y;
  out.yaw() = in.yaw;
}

void ToWire(const msgs::ObstacleReport& in, wire::ObstacleReport& out) {
  ToWire(in.header, out.header());
  CopyBounded(in.robot, out.robot(), "ObstacleReport.robot");
  out.has_pose() = in.has_pose;
  out.source() = static_cast<std::uint16_t>(in.source);
  out.x() = in.x;
  out.y() = in.y;
  out.yaw() = in.yaw;
  out.sensor() = static_cast<std::uint8_t>(in.sensor);
  out.sonar_ranges() = in.sonar_ranges;
  ToWire(in.scan, out.scan());
}

void FromWire(wire::RobotMessage&& in, msgs::RobotMessage& out) {
  out.sender = in.sender().to_string();
  out.text = in.text().to_string();
  out.stamp_ns = in.stamp_ns();
  out.number = in.number();
}

void FromWire(wire::SonarRing&& in, msgs::SonarRing& out) {
  FromWire(std::move(in.header()), out.header);
  out.field_of_view = in.field_of_view();
  out.min_range = in.min_range();
  out.max_range = in.max_range();
  out.ranges = in.ranges();
}

void FromWire(wire::CompassHeading&& in, msgs::CompassHeading& out) {
  FromWire(std::move(in.header()), out.header);
  out.yaw = in.yaw();
  out.variance = in.variance();
}

void FromWire(wire::PanTiltState&& in, msgs::PanTiltState& out) {
  FromWire(std::move(in.header()), out.header);
  out.pan = in.pan();
  out.tilt = in.tilt();
  out.moving = in.moving();
}

void FromWire(wire::PanTiltCommand&& in, msgs::PanTiltCommand& out) {
  FromWire(std::move(in.header()), out.header);
  out.pan = in.pan();
  out.tilt = in.tilt();
}

void FromWire(wire::PositionReport&& in, msgs::PositionReport& out) {
  FromWire(std::move(in.header()), out.header);
  out.robot = in.robot().to_string();
  out.source = static_cast<msgs::ReportSource>(in.source());
  out.x = in.x();
  out.y = in.y();
  out.yaw = in.yaw();
}

void FromWire(wire::ObstacleReport&& in, msgs::ObstacleReport& out) {
  FromWire(std::move(in.header()), out.header);
  out.robot = in.robot().to_string();
  out.has_pose = in.has_pose();
  out.source = static_cast<msgs::ReportSource>(in.source());
  out.x = in.x();
  out.y = in.y();
  out.yaw = in.yaw();
  out.sensor = static_cast<msgs::ObstacleSensor>(in.sensor());
  out.sonar_ranges = in.sonar_ranges();
  FromWire(std::move(in.scan()), out.scan);
}

}  // namespace overwatch::dds::fastdds
