// Map-server report conversions (conversions.hpp).
#include "overwatch/dds/conversions.hpp"

namespace overwatch::dds {

namespace {

constexpr const char* kMapFrame = "map";

// The robot pose part of an obstacle report.
void SetPose(const std::optional<Pose2D>& pose, map::PositionSource source,
             msgs::ObstacleReport& out) {
  out.has_pose = pose.has_value();
  out.source = ToMsg(source);
  if (pose) {
    out.x = pose->x_m;
    out.y = pose->y_m;
    out.yaw = pose->yaw_rad;
  }
}

std::optional<Pose2D> PoseOf(const msgs::ObstacleReport& report) {
  if (!report.has_pose) return std::nullopt;
  return Pose2D{report.x, report.y, report.yaw};
}

}  // namespace

msgs::ReportSource ToMsg(map::PositionSource source) {
  switch (source) {
    case map::PositionSource::kOdometry: return msgs::ReportSource::kOdometry;
    case map::PositionSource::kGps: return msgs::ReportSource::kGps;
    case map::PositionSource::kInu: return msgs::ReportSource::kInu;
    case map::PositionSource::kCompass: return msgs::ReportSource::kCompass;
  }
  return msgs::ReportSource::kOdometry;  // unreachable: the switch is exhaustive
}

std::optional<map::PositionSource> ToCore(msgs::ReportSource source) {
  switch (source) {
    case msgs::ReportSource::kOdometry: return map::PositionSource::kOdometry;
    case msgs::ReportSource::kGps: return map::PositionSource::kGps;
    case msgs::ReportSource::kInu: return map::PositionSource::kInu;
    case msgs::ReportSource::kCompass: return map::PositionSource::kCompass;
  }
  return std::nullopt;  // a number from the wire that Table A-1 does not define
}

msgs::PositionReport ToMsg(const map::PositionReport& report) {
  return msgs::PositionReport{MakeHeader(report.stamp_ns, kMapFrame), report.robot,
                              ToMsg(report.source),                   report.pose.x_m,
                              report.pose.y_m,                        report.pose.yaw_rad};
}

std::optional<map::PositionReport> ToCore(const msgs::PositionReport& report) {
  const auto source = ToCore(report.source);
  if (!source) return std::nullopt;
  return map::PositionReport{report.robot, *source, ToNanoseconds(report.header.stamp),
                             Pose2D{report.x, report.y, report.yaw}};
}

msgs::ObstacleReport ToMsg(const map::SonarReport& report, map::PositionSource pose_source) {
  msgs::ObstacleReport out;
  out.header = MakeHeader(report.stamp_ns, kMapFrame);
  out.robot = report.robot;
  SetPose(report.pose, pose_source, out);
  out.sensor = msgs::ObstacleSensor::kSonar;
  for (std::size_t i = 0; i < out.sonar_ranges.size(); ++i) {
    out.sonar_ranges[i] = static_cast<float>(report.ranges_m[i]);
  }
  return out;
}

msgs::ObstacleReport ToMsg(const map::LadarReport& report, map::PositionSource pose_source) {
  msgs::ObstacleReport out;
  out.header = MakeHeader(report.stamp_ns, kMapFrame);
  out.robot = report.robot;
  SetPose(report.pose, pose_source, out);
  out.sensor = msgs::ObstacleSensor::kLadar;
  out.scan = ToMsg(report.scan, MakeHeader(report.stamp_ns, report.robot + "/ladar"));
  return out;
}

std::optional<ObstacleReportVariant> ToCore(const msgs::ObstacleReport& report) {
  const std::int64_t stamp_ns = ToNanoseconds(report.header.stamp);
  switch (report.sensor) {
    case msgs::ObstacleSensor::kSonar: {
      map::SonarReport sonar{report.robot, stamp_ns, PoseOf(report), {}};
      for (std::size_t i = 0; i < sonar.ranges_m.size(); ++i) {
        sonar.ranges_m[i] = report.sonar_ranges[i];
      }
      return sonar;
    }
    case msgs::ObstacleSensor::kLadar:
      return map::LadarReport{report.robot, stamp_ns, PoseOf(report), ToCore(report.scan)};
  }
  return std::nullopt;  // a sensor number from the wire that the IDL does not define
}

}  // namespace overwatch::dds
