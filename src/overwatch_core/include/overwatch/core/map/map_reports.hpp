#pragma once
// What robots send to the map server (ARL-MR-589 2.2): position reports and obstacle reports,
// each tagged with its source. Times are the sender's clock in nanoseconds; poses are world
// frame (REP-103, metres, radians).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::map {

// Table A-1 gives these the wire numbers 167 / 267 / 367 / 467; those numbers belong in the IDL
// only (see docs/mapping.md), never in logic.
enum class PositionSource : std::uint8_t { kOdometry, kGps, kInu, kCompass };
std::string_view to_string(PositionSource s);
inline constexpr int kNumPositionSources = 4;

enum class ObstacleSource : std::uint8_t { kSonar, kLadar };
std::string_view to_string(ObstacleSource s);
inline constexpr int kNumObstacleSources = 2;

// kOdometry, kGps and kInu give a full pose. kCompass gives a heading only: pose.yaw_rad is used
// and x_m, y_m are ignored.
struct PositionReport {
  std::string robot;  // e.g. "r4"; not empty
  PositionSource source = PositionSource::kOdometry;
  std::int64_t stamp_ns = 0;
  Pose2D pose;
};

// One sonar ring (metres by sonar index, the robot's robot::SonarLayout). pose: the robot's pose when the
// ring was taken; empty = the robot's latest position.
struct SonarReport {
  static constexpr ObstacleSource kSource = ObstacleSource::kSonar;
  std::string robot;
  std::int64_t stamp_ns = 0;
  std::optional<Pose2D> pose;
  robot::SonarRing ranges_m{};
};

// One LADAR scan in the sensor frame (mounted at SharedMapOptions::ladar_mount). pose as above.
struct LadarReport {
  static constexpr ObstacleSource kSource = ObstacleSource::kLadar;
  std::string robot;
  std::int64_t stamp_ns = 0;
  std::optional<Pose2D> pose;
  robot::LadarScan scan;
};

// What became of one report (an expected per-cycle outcome, not an error).
enum class ReportOutcome : std::uint8_t {
  kFused,          // applied to the grid / track
  kNoPose,         // obstacle or compass report for a robot with no position yet: dropped
  kStale,          // position report older than the robot's latest: kept out of the track
  kTooManyRobots,  // a robot beyond SharedMapOptions::max_robots: dropped
  kInvalid,        // empty robot name, non-finite pose or a malformed scan: dropped
};
std::string_view to_string(ReportOutcome o);

}  // namespace overwatch::map
