#pragma once
// Message <-> core conversions, all in one place: overwatch::msgs structs (the topic types) to
// and from the core's structs, cv::Mat images and Eigen types. Free functions, no state, no
// DDS. Units: metres, radians (REP-103), nanoseconds for stamps.
//
// ToMsg(...) builds a message from core values; ToCore(...) goes back. A message from the wire
// that cannot be converted (wrong encoding, inconsistent sizes) gives std::nullopt, never a
// throw; a core value that cannot be a message (e.g. a non-CV_8UC3 image) throws
// std::invalid_argument (a programming error in the caller).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "overwatch/core/map/map_reports.hpp"
#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/msgs/all.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/robot/sensors.hpp"

namespace overwatch::dds {

// Time. ToTime floors: -1 ns is {-1 s, 999999999 ns}.
msgs::Time ToTime(std::int64_t stamp_ns);
std::int64_t ToNanoseconds(const msgs::Time& time);
msgs::Header MakeHeader(std::int64_t stamp_ns, std::string frame_id);
msgs::Clock ToClock(std::int64_t now_ns);

// Eigen.
Eigen::Vector3d ToEigen(const msgs::Point& p);
Eigen::Vector3d ToEigen(const msgs::Vector3& v);
Eigen::Quaterniond ToEigen(const msgs::Quaternion& q);
msgs::Point ToPointMsg(const Eigen::Vector3d& p);
msgs::Vector3 ToVector3Msg(const Eigen::Vector3d& v);
msgs::Quaternion ToQuaternionMsg(const Eigen::Quaterniond& q);

// Planar geometry: yaw about +z; ToCore takes the yaw of any orientation (roll/pitch dropped).
msgs::Quaternion YawToQuaternion(double yaw_rad);
double QuaternionToYaw(const msgs::Quaternion& q);
msgs::Pose ToMsg(const Pose2D& pose);
Pose2D ToCore(const msgs::Pose& pose);
msgs::Twist ToMsg(const Twist2D& twist);  // linear.x, angular.z
Twist2D ToCore(const msgs::Twist& twist);

// Odometry: pose in odom_frame, twist in body_frame (nav_msgs/Odometry conventions).
msgs::Odometry ToMsg(const Odometry2D& odometry, const msgs::Header& header,
                     std::string body_frame);
Odometry2D ToCore(const msgs::Odometry& odometry);

// Images. ToImageMsg: rgb must be CV_8UC3 in RGB order; encoding "rgb8", the pixels copied.
// ToRgbMat: rgb8, bgr8 (converted) and mono8 (expanded); nullopt for other encodings or when
// data is shorter than step * height, step < width * channels, or width or height is over
// INT_MAX (what a cv::Mat can have).
msgs::Image ToImageMsg(const cv::Mat& rgb, const msgs::Header& header);
std::optional<cv::Mat> ToRgbMat(const msgs::Image& image);

// Sonar: field of view and range limits from the robot's sonar layout (its robot config).
msgs::SonarRing ToMsg(const robot::SonarRing& ranges_m, const robot::SonarLayout& layout,
                      const msgs::Header& header);
robot::SonarRing ToCore(const msgs::SonarRing& ring);

// Compass: world yaw, radians CCW from +x.
msgs::CompassHeading ToCompassMsg(double yaw_rad, const msgs::Header& header,
                                  double variance = 0);

// LADAR: angle_max = angle_min + (n - 1) * increment; range_min 0.
msgs::LaserScan ToMsg(const robot::LadarScan& scan, const msgs::Header& header);
robot::LadarScan ToCore(const msgs::LaserScan& scan);

// Robot messages. ToMsg throws std::invalid_argument for a sender over 32 or a text over 80
// characters (the IDL bounds); ToCore never throws.
msgs::RobotMessage ToMsg(const protocol::RobotMessage& message);
protocol::RobotMessage ToCore(const msgs::RobotMessage& message);

// Occupancy grid: cells is CV_8SC1, rows = height (row 0 at the origin, as the message's data),
// values -1 (unknown) or 0..100. ToGridMat: nullopt when data.size() != width * height or
// width or height is over INT_MAX.
msgs::OccupancyGrid ToOccupancyGridMsg(const cv::Mat& cells, float resolution_m,
                                       const Pose2D& origin, const msgs::Header& header);
std::optional<cv::Mat> ToGridMat(const msgs::OccupancyGrid& grid);

// Map-server reports (frame "map"). The wire carries the source as one of
// msgs::ReportSource_Constants and the sensor as one of msgs::ObstacleReport_Constants::SENSOR_*
// (the IDL's numbers); a value that names none of them gives nullopt. The core's obstacle
// reports do not say where their pose came from: ToMsg takes it (pose_source), ToCore drops it.
std::uint16_t ToReportSource(map::PositionSource source);
std::optional<map::PositionSource> ToPositionSource(std::uint16_t source);
msgs::PositionReport ToMsg(const map::PositionReport& report);
std::optional<map::PositionReport> ToCore(const msgs::PositionReport& report);
msgs::ObstacleReport ToMsg(const map::SonarReport& report, map::PositionSource pose_source);
msgs::ObstacleReport ToMsg(const map::LadarReport& report, map::PositionSource pose_source);
using ObstacleReportVariant = std::variant<map::SonarReport, map::LadarReport>;
std::optional<ObstacleReportVariant> ToCore(const msgs::ObstacleReport& report);

}  // namespace overwatch::dds
