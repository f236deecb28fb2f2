#pragma once
// Topic names: ROS 2 conventions ("rt/" + the ROS name), one namespace per robot.
// docs/topics.md tabulates every topic with its type, QoS profile, publisher and subscribers.
#include <cstdint>
#include <string>
#include <string_view>

namespace overwatch::dds::topics {

enum class CameraSide : std::uint8_t { kLeft, kRight };
std::string_view to_string(CameraSide side);  // "left" / "right"

// True for a valid robot name: [a-z][a-z0-9_]* (a ROS 2 namespace token), at most 32 chars.
bool IsValidRobotName(std::string_view robot);

// Per-robot topics; each throws std::invalid_argument for an invalid robot name.
std::string CmdVel(std::string_view robot);                         // geometry_msgs/Twist
std::string CameraImage(std::string_view robot, CameraSide side);   // sensor_msgs/Image
std::string PanTiltCommand(std::string_view robot, CameraSide side);
std::string PanTiltState(std::string_view robot, CameraSide side);
std::string Sonar(std::string_view robot);                          // overwatch SonarRing
std::string Compass(std::string_view robot);                        // CompassHeading
std::string Odometry(std::string_view robot);                       // nav_msgs/Odometry
std::string Scan(std::string_view robot);                           // sensor_msgs/LaserScan
std::string Message(std::string_view robot);                        // RobotMessage

// Shared topics.
inline constexpr std::string_view kMap = "rt/map";                  // nav_msgs/OccupancyGrid
inline constexpr std::string_view kMapPositions = "rt/map/position";   // PositionReport
inline constexpr std::string_view kMapObstacles = "rt/map/obstacles";  // ObstacleReport
inline constexpr std::string_view kMapCover = "rt/map/cover";          // CoverSighting
inline constexpr std::string_view kMapCoverSegments = "rt/map/cover_segments";  // CoverSegments
inline constexpr std::string_view kClock = "rt/clock";              // rosgraph_msgs/Clock

}  // namespace overwatch::dds::topics
