#pragma once
// Map-server inputs from the wire to overwatch::map's report structs. (Candidates for
// overwatch_dds/conversions.hpp, where every other message <-> core conversion lives.)
// Nothing here throws: a value that cannot be converted gives std::nullopt.
#include <optional>
#include <string>

#include "overwatch/core/map/map_reports.hpp"
#include "overwatch/msgs/all.hpp"

namespace overwatch::nodes {

// nullopt for a source value outside ReportSource (anything may come from the wire).
std::optional<map::PositionSource> ToPositionSource(std::uint16_t source);
std::optional<map::PositionReport> ToMapReport(const msgs::PositionReport& report);
// Obstacles from a robot's own sensor topics, placed at the robot's latest position.
map::SonarReport ToSonarReport(const std::string& robot, const msgs::SonarRing& ring);
map::LadarReport ToLadarReport(const std::string& robot, const msgs::LaserScan& scan);

}  // namespace overwatch::nodes
