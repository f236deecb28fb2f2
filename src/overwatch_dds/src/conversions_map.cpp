// Map-server report conversions (conversions.hpp).
#include "overwatch/dds/conversions.hpp"

namespace overwatch::dds {

namespace {

constexpr const char* kMapFrame = "map";

// The robot pose part of an obstacle report.
void SetPose(const std::optional<Pose2D>& pose, map::PositionSource source,
             msgs::ObstacleReport& out) {
  out.has_pose = pose.has_value();
  out.source = ToReportSource(source);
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

std::uint16_t ToReportSource(map::PositionSource source) {
  namespace wire = msgs::ReportSource_Constants;
  switch (source) {
    case map::PositionSource::kOdometry: return wire::ODOMETRY;
    case map::PositionSource::kGps: return wire::GPS;
    case map::PositionSource::kInu: return wire::INU;
    case map::PositionSource::kCompass: return wire::COMPASS;
  }
  return wire::ODOMETRY;  // unreachable: the switch is exhaustive
}

std::optional<map::PositionSource> ToPositionSource(std::uint16_t source) {
  namespace wire = msgs::ReportSource_Constants;
  switch (source) {
    case wire::ODOMETRY: return map::PositionSource::kOdometry;
    case wire::GPS: return map::PositionSource::kGps;
    case wire::INU: return map::PositionSource::kInu;
    case wire::COMPASS: return map::PositionSource::kCompass;
    default: return std::nullopt;  // a number from the wire that Table A-1 does not define
  }
}

msgs::PositionReport ToMsg(const map::PositionReport& report) {
  return msgs::PositionReport{MakeHeader(report.stamp_ns, kMapFrame), report.robot,
                              ToReportSource(report.source),          report.pose.x_m,
                              report.pose.y_m,                        report.pose.yaw_rad};
}

std::optional<map::PositionReport> ToCore(const msgs::PositionReport& report) {
  const auto source = ToPositionSource(report.source);
  if (!source) return std::nullopt;
  return map::PositionReport{report.robot, *source, ToNanoseconds(report.header.stamp),
                             Pose2D{report.x, report.y, report.yaw}};
}

msgs::ObstacleReport ToMsg(const map::SonarReport& report, map::PositionSource pose_source) {
  msgs::ObstacleReport out;
  out.header = MakeHeader(report.stamp_ns, kMapFrame);
  out.robot = report.robot;
  SetPose(report.pose, pose_source, out);
  out.sensor = msgs::ObstacleReport_Constants::SENSOR_SONAR;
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
  out.sensor = msgs::ObstacleReport_Constants::SENSOR_LADAR;
  out.scan = ToMsg(report.scan, MakeHeader(report.stamp_ns, report.robot + "/ladar"));
  return out;
}

std::optional<ObstacleReportVariant> ToCore(const msgs::ObstacleReport& report) {
  const std::int64_t stamp_ns = ToNanoseconds(report.header.stamp);
  switch (report.sensor) {
    case msgs::ObstacleReport_Constants::SENSOR_SONAR: {
      map::SonarReport sonar{report.robot, stamp_ns, PoseOf(report), {}};
      for (std::size_t i = 0; i < sonar.ranges_m.size(); ++i) {
        sonar.ranges_m[i] = report.sonar_ranges[i];
      }
      return sonar;
    }
    case msgs::ObstacleReport_Constants::SENSOR_LADAR:
      return map::LadarReport{report.robot, stamp_ns, PoseOf(report), ToCore(report.scan)};
    default: return std::nullopt;  // a sensor number from the wire that the IDL does not define
  }
}

}  // namespace overwatch::dds
