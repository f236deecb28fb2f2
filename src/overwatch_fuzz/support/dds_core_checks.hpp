#pragma once
// What the DDS target checks once a vendor has accepted a payload: the message -> core
// conversions of overwatch_dds (conversions.hpp) on it, and the core's consumers of what they
// give (the shared map for obstacle and position reports, the message parser for robot
// messages). The conversions' contract: never a throw, nullopt for a message that cannot be
// converted (lying image or grid sizes, an unknown source or sensor), otherwise a core value
// that says what the message says (sizes, pixels, cells, ranges bit for bit, NaN included).
// Topic types without a core conversion (PanTilt*, CompassHeading) get only the stamp check.
// The cover topics (dds_cover_checks.cpp) go through overwatch_nodes' cover wire
// (nodes/map/cover_wire.hpp), the one decoder the map server and the behavior nodes share.
#include "overwatch/msgs/all.hpp"

namespace overwatch::fuzz {

void CheckToCore(const msgs::Image& image);
void CheckToCore(const msgs::OccupancyGrid& grid);
void CheckToCore(const msgs::LaserScan& scan);
void CheckToCore(const msgs::SonarRing& ring);
void CheckToCore(const msgs::Odometry& odometry);
void CheckToCore(const msgs::Twist& twist);
void CheckToCore(const msgs::PositionReport& report);
void CheckToCore(const msgs::ObstacleReport& report);
void CheckToCore(const msgs::RobotMessage& message);
void CheckToCore(const msgs::Clock& clock);
void CheckToCore(const msgs::CompassHeading& heading);
void CheckToCore(const msgs::PanTiltCommand& command);
void CheckToCore(const msgs::PanTiltState& state);
void CheckToCore(const msgs::CoverSighting& sighting);
void CheckToCore(const msgs::CoverSegments& segments);

// ToTime(ToNanoseconds(t)) is t for every stamp a sender could have made (nanosec < 1e9).
void CheckStamp(const msgs::Time& t);

}  // namespace overwatch::fuzz
