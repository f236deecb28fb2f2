#pragma once
// Vendor-neutral mirrors of idl/overwatch_msgs (same fields, same order). The numbers and
// string bounds below are the IDL's; each vendor backend static_asserts that they still match
// the generated code, so the IDL stays the single source of truth.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/msgs/builtin_interfaces.hpp"
#include "overwatch/msgs/geometry_msgs.hpp"
#include "overwatch/msgs/sensor_msgs.hpp"

namespace overwatch::msgs {

inline constexpr std::size_t kMaxNameLength = 32;  // string<32> sender / robot
inline constexpr std::size_t kMaxTextLength = 80;  // string<80> text
inline constexpr std::size_t kSonarCount = 17;     // SONAR_COUNT

// RobotMessage.idl: one sample on a robot's message line.
struct RobotMessage {
  std::string sender;  // at most kMaxNameLength characters
  std::string text;    // at most kMaxTextLength characters
  std::int64_t stamp_ns = 0;
  std::uint32_t number = 0;
};

// SonarRing.idl: ranges in metres by sonar index (geometry: overwatch::sonar::kSonarLayout).
struct SonarRing {
  Header header;
  float field_of_view = 0;  // radians, full cone
  float min_range = 0;      // metres
  float max_range = 0;
  std::array<float, kSonarCount> ranges{};
};

// CompassHeading.idl: world yaw, radians CCW from +x (east).
struct CompassHeading {
  Header header;
  double yaw = 0;
  double variance = 0;  // radians^2, 0 = unknown
};

// PanTiltState.idl: radians relative to the body, pan + = left, tilt + = up.
struct PanTiltState {
  Header header;
  double pan = 0;
  double tilt = 0;
  bool moving = false;
};

// PanTiltCommand.idl: absolute targets, same convention as PanTiltState.
struct PanTiltCommand {
  Header header;
  double pan = 0;
  double tilt = 0;
};

// ReportSource.idl (ARL-MR-589 Table A-1). A value read from the wire may be none of these.
enum class ReportSource : std::uint16_t {
  kOdometry = 167,
  kGps = 267,
  kInu = 367,
  kCompass = 467,
};

inline std::string_view to_string(ReportSource s) {
  switch (s) {
    case ReportSource::kOdometry: return "odometry";
    case ReportSource::kGps: return "gps";
    case ReportSource::kInu: return "inu";
    case ReportSource::kCompass: return "compass";
  }
  return "unknown";
}

// ObstacleReport_Constants::SENSOR_*.
enum class ObstacleSensor : std::uint8_t {
  kSonar = 1,
  kLadar = 2,
};

inline std::string_view to_string(ObstacleSensor s) {
  switch (s) {
    case ObstacleSensor::kSonar: return "sonar";
    case ObstacleSensor::kLadar: return "ladar";
  }
  return "unknown";
}

// PositionReport.idl: a robot's position in the map frame.
struct PositionReport {
  Header header;
  std::string robot;  // at most kMaxNameLength characters
  ReportSource source = ReportSource::kOdometry;
  double x = 0;
  double y = 0;
  double yaw = 0;
};

// ObstacleReport.idl: a sonar ring or a LADAR scan, with the robot pose when sensed.
struct ObstacleReport {
  Header header;
  std::string robot;  // at most kMaxNameLength characters
  bool has_pose = false;
  ReportSource source = ReportSource::kOdometry;  // of the pose
  double x = 0;
  double y = 0;
  double yaw = 0;
  ObstacleSensor sensor = ObstacleSensor::kSonar;
  std::array<float, kSonarCount> sonar_ranges{};  // kSonar
  LaserScan scan;                                 // kLadar
};

inline bool operator==(const RobotMessage& a, const RobotMessage& b) {
  return a.sender == b.sender && a.text == b.text && a.stamp_ns == b.stamp_ns &&
         a.number == b.number;
}
inline bool operator==(const SonarRing& a, const SonarRing& b) {
  return a.header == b.header && a.field_of_view == b.field_of_view &&
         a.min_range == b.min_range && a.max_range == b.max_range && a.ranges == b.ranges;
}
inline bool operator==(const CompassHeading& a, const CompassHeading& b) {
  return a.header == b.header && a.yaw == b.yaw && a.variance == b.variance;
}
inline bool operator==(const PanTiltState& a, const PanTiltState& b) {
  return a.header == b.header && a.pan == b.pan && a.tilt == b.tilt && a.moving == b.moving;
}
inline bool operator==(const PanTiltCommand& a, const PanTiltCommand& b) {
  return a.header == b.header && a.pan == b.pan && a.tilt == b.tilt;
}
inline bool operator==(const PositionReport& a, const PositionReport& b) {
  return a.header == b.header && a.robot == b.robot && a.source == b.source && a.x == b.x &&
         a.y == b.y && a.yaw == b.yaw;
}
inline bool operator==(const ObstacleReport& a, const ObstacleReport& b) {
  return a.header == b.header && a.robot == b.robot && a.has_pose == b.has_pose &&
         a.source == b.source && a.x == b.x && a.y == b.y && a.yaw == b.yaw &&
         a.sensor == b.sensor && a.sonar_ranges == b.sonar_ranges && a.scan == b.scan;
}

}  // namespace overwatch::msgs
