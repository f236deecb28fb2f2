#include "overwatch/nodes/map/map_inputs.hpp"

#include "overwatch/dds/conversions.hpp"

namespace overwatch::nodes {

std::optional<map::PositionSource> ToPositionSource(std::uint16_t source) {
  return dds::ToPositionSource(source);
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
