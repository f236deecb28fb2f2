#pragma once
// Synthetic sensor data for the map tests: a robot facing an infinite straight wall.
#include <Eigen/Core>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/core/map/sensor_footprint.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::map::scenes {

// A wall perpendicular to the robot's heading, distance_m ahead of the body origin.
struct Wall {
  Eigen::Vector2d point;   // a point on the wall
  Eigen::Vector2d normal;  // unit, pointing away from the robot
};
Wall WallAhead(const Pose2D& robot, double distance_m);

// The world point distance_m ahead of the robot along its heading, offset lateral_m to its left.
Eigen::Vector2d Ahead(const Pose2D& robot, double distance_m, double lateral_m = 0);

// Range along a ray to the wall; +inf when the ray does not reach it.
double RangeToWall(const Eigen::Vector2d& from, double heading_rad, const Wall& wall);

// What each sonar of the ATRV-Jr ring reports: the nearest wall range within its 25-degree cone
// (sampled), +inf when that is at or beyond the ring's max range.
robot::SonarRing SonarRingFacing(const Pose2D& robot, const Wall& wall);

// The ATRV-Jr's sonar ring (the shipped robot config) and the map's model of it.
const robot::SonarLayout& AtrvJrSonar();
SonarModel AtrvJrSonarModel();

// A LADAR at the body origin, rays every degree over [-90, 90] degrees, range_max 8 m.
robot::LadarScan LadarScanFacing(const Pose2D& robot, const Wall& wall);

}  // namespace overwatch::map::scenes
