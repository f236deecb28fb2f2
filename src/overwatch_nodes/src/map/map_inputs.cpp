#include "overwatch/nodes/map/map_inputs.hpp"

#include "overwatch/dds/conversions.hpp"

namespace overwatch::nodes {

std::optional<map::PositionSource> ToPositionSource(msgs::ReportSource source) {
  switch (source) {
    case msgs::ReportSource::kOdometry: return map::PositionSource::kOdometry;
    case msgs::ReportSource::kGps: return map::PositionSource::kGps;
    case msgs::ReportSource::kInu: return map::PositionSource::kInu;
    case msgs::ReportSource::kCompass: return map::PositionSource::kCompass;
  }
  return std::nullopt;
}

std::optional<map::PositionReport> ToMapReport(const msgs::PositionReport& report) {
  const std::optional<map::PositionSource> source = ToPositionSource(report.source);
  if (!source) return std::nullopt;
  map::PositionReport r;
  r.robot = report.robot;
  r.source = *source;
  r.stamp_ns = dds::ToNanoseconds(report.header.stamp);
  r.pose = {report.x, report.y, report.yaw};
  return r;
}

map::SonarReport ToSonarReport(const std::string& robot, const msgs::SonarRing& ring) {
  map::SonarReport r;
  r.robot = robot;
  r.stamp_ns = dds::ToNanoseconds(ring.header.stamp);
  r.ranges_m = dds::ToCore(ring);
  return r;
}

map::LadarReport ToLadarReport(const std::string& robot, const msgs::LaserScan& scan) {
  map::LadarReport r;
  r.robot = robot;
  r.stamp_ns = dds::ToNanoseconds(scan.header.stamp);
  r.scan = dds::ToCore(scan);
  return r;
}

}  // namespace overwatch::nodes
