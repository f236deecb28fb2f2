#include "overwatch/core/map/map_reports.hpp"

namespace overwatch::map {

std::string_view to_string(PositionSource s) {
  switch (s) {
    case PositionSource::kOdometry: return "odometry";
    case PositionSource::kGps: return "gps";
    case PositionSource::kInu: return "inu";
    case PositionSource::kCompass: return "compass";
  }
  return "invalid";
}

std::string_view to_string(ObstacleSource s) {
  switch (s) {
    case ObstacleSource::kSonar: return "sonar";
    case ObstacleSource::kLadar: return "ladar";
  }
  return "invalid";
}

std::string_view to_string(ReportOutcome o) {
  switch (o) {
    case ReportOutcome::kFused: return "fused";
    case ReportOutcome::kNoPose: return "no_pose";
    case ReportOutcome::kStale: return "stale";
    case ReportOutcome::kTooManyRobots: return "too_many_robots";
    case ReportOutcome::kInvalid: return "invalid";
  }
  return "invalid";
}

}  // namespace overwatch::map
