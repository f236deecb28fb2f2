#include "overwatch/core/map/shared_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "overwatch/core/geometry/transform.hpp"

namespace overwatch::map {
namespace {

constexpr int kMaxRobots = 8;  // the snapshot palette has eight colours

std::size_t IndexOf(PositionSource s) { return static_cast<std::size_t>(s); }
std::size_t IndexOf(ObstacleSource s) { return static_cast<std::size_t>(s); }

bool FiniteIfSet(const std::optional<Pose2D>& pose) {
  return !pose || geometry::IsFinite(*pose);
}

const SharedMapOptions& Validated(const SharedMapOptions& options) {
  options.Validate();
  return options;
}

}  // namespace

void SharedMapOptions::Validate() const {
  grid.Validate();
  sonar.Validate();
  if (!geometry::IsFinite(ladar_mount)) {
    throw std::invalid_argument(
        "SharedMapOptions.ladar_mount: x_m, y_m and yaw_rad must be finite");
  }
  if (max_robots < 1 || max_robots > kMaxRobots) {
    throw std::invalid_argument("SharedMapOptions.max_robots = " + std::to_string(max_robots) +
                                ": must be in [1, " + std::to_string(kMaxRobots) + "]");
  }
  if (!std::isfinite(track_spacing_m) || track_spacing_m < 0) {
    throw std::invalid_argument("SharedMapOptions.track_spacing_m = " +
                                std::to_string(track_spacing_m) + ": must be finite and >= 0");
  }
  if (max_track_points < 2) {
    throw std::invalid_argument("SharedMapOptions.max_track_points = " +
                                std::to_string(max_track_points) + ": must be >= 2");
  }
}

SharedMap::SharedMap(const SharedMapOptions& options)
    : options_(Validated(options)), grid_(options_.grid) {
  tracks_.reserve(static_cast<std::size_t>(options_.max_robots));  // FindTrack pointers stay valid
}

const RobotTrack* SharedMap::FindTrack(std::string_view robot) const {
  const auto it = std::find_if(tracks_.begin(), tracks_.end(),
                               [&](const RobotTrack& t) { return t.robot == robot; });
  return it == tracks_.end() ? nullptr : &*it;
}

RobotTrack* SharedMap::FindOrAddTrack(const std::string& robot) {
  for (RobotTrack& t : tracks_) {
    if (t.robot == robot) return &t;
  }
  if (static_cast<int>(tracks_.size()) >= options_.max_robots) return nullptr;
  tracks_.push_back(RobotTrack{});
  tracks_.back().robot = robot;
  return &tracks_.back();
}

ReportOutcome SharedMap::Add(const PositionReport& report) {
  if (report.robot.empty() || !geometry::IsFinite(report.pose)) return ReportOutcome::kInvalid;
  RobotTrack* track = FindOrAddTrack(report.robot);
  if (track == nullptr) return ReportOutcome::kTooManyRobots;
  std::optional<std::int64_t>& newest = track->newest_stamp_ns[IndexOf(report.source)];
  if (newest && report.stamp_ns < *newest) return ReportOutcome::kStale;
  const ReportOutcome outcome = report.source == PositionSource::kCompass
                                    ? AddHeading(*track, report)
                                    : AddFullPose(*track, report);
  if (outcome == ReportOutcome::kFused) {
    newest = report.stamp_ns;
    ++track->position_reports[IndexOf(report.source)];
  }
  return outcome;
}

ReportOutcome SharedMap::AddHeading(RobotTrack& track, const PositionReport& report) {
  if (!track.pose) return ReportOutcome::kNoPose;
  if (report.stamp_ns >= track.heading_stamp_ns) {
    track.pose->yaw_rad = geometry::WrapAngle(report.pose.yaw_rad);
    track.heading_stamp_ns = report.stamp_ns;
  }
  return ReportOutcome::kFused;
}

ReportOutcome SharedMap::AddFullPose(RobotTrack& track, const PositionReport& report) {
  const bool first = !track.pose;
  if (first) track.pose = Pose2D{};
  if (first || report.stamp_ns >= track.position_stamp_ns) {
    track.pose->x_m = report.pose.x_m;
    track.pose->y_m = report.pose.y_m;
    track.position_stamp_ns = report.stamp_ns;
  }
  if (first || report.stamp_ns >= track.heading_stamp_ns) {
    track.pose->yaw_rad = geometry::WrapAngle(report.pose.yaw_rad);
    track.heading_stamp_ns = report.stamp_ns;
  }
  AppendToPath(track.paths[IndexOf(report.source)], report);
  return ReportOutcome::kFused;
}

void SharedMap::AppendToPath(std::deque<TrackPoint>& path, const PositionReport& report) const {
  const TrackPoint point{report.pose.x_m, report.pose.y_m, report.stamp_ns};
  if (!path.empty() && std::hypot(point.x_m - path.back().x_m, point.y_m - path.back().y_m) <
                           options_.track_spacing_m) {
    return;
  }
  path.push_back(point);
  while (path.size() > options_.max_track_points) path.pop_front();
}

std::optional<Pose2D> SharedMap::ObservationPose(const RobotTrack& track,
                                                 const std::optional<Pose2D>& reported) const {
  return reported ? reported : track.pose;
}

void SharedMap::Apply(const Footprint& footprint) {
  if (!footprint.empty()) grid_.Update(footprint.roi, footprint.free, footprint.hit);
}

ReportOutcome SharedMap::Add(const SonarReport& report) {
  if (report.robot.empty() || !FiniteIfSet(report.pose)) return ReportOutcome::kInvalid;
  if (!report.pose && FindTrack(report.robot) == nullptr) return ReportOutcome::kNoPose;
  RobotTrack* track = FindOrAddTrack(report.robot);
  if (track == nullptr) return ReportOutcome::kTooManyRobots;
  const std::optional<Pose2D> pose = ObservationPose(*track, report.pose);
  if (!pose) return ReportOutcome::kNoPose;
  Apply(SonarRingFootprint(grid_, *pose, report.ranges_m, options_.sonar));
  ++track->obstacle_reports[IndexOf(SonarReport::kSource)];
  return ReportOutcome::kFused;
}

ReportOutcome SharedMap::Add(const LadarReport& report) {
  if (report.robot.empty() || !FiniteIfSet(report.pose) || !ValidScan(report.scan)) {
    return ReportOutcome::kInvalid;
  }
  if (!report.pose && FindTrack(report.robot) == nullptr) return ReportOutcome::kNoPose;
  RobotTrack* track = FindOrAddTrack(report.robot);
  if (track == nullptr) return ReportOutcome::kTooManyRobots;
  const std::optional<Pose2D> pose = ObservationPose(*track, report.pose);
  if (!pose) return ReportOutcome::kNoPose;
  const Pose2D sensor = geometry::Compose(*pose, options_.ladar_mount);
  Apply(LadarScanFootprint(grid_, sensor, report.scan));
  ++track->obstacle_reports[IndexOf(LadarReport::kSource)];
  return ReportOutcome::kFused;
}

}  // namespace overwatch::map
