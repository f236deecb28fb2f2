#pragma once
// The map server's core (ARL-MR-589 2.2): fuses position reports and sonar / LADAR obstacle
// reports from up to five robots into one occupancy grid, and keeps each robot's tracks.
// Pure and single-threaded: the caller serialises calls (the DDS server owns one instance and
// feeds it from its reader callbacks or its loop). Time comes in with the reports; nothing
// reads a clock.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/robot/pose.hpp"
#include "overwatch/core/map/map_reports.hpp"
#include "overwatch/core/map/occupancy_grid.hpp"
#include "overwatch/core/map/sensor_footprint.hpp"

namespace overwatch::map {

struct SharedMapOptions {
  GridOptions grid;
  SonarModel sonar;                 // the robots' ring: SonarModel::Of(their robot config's layout)
  Pose2D ladar_mount;               // LADAR frame in the body frame; default: body origin, forward
  int max_robots = 5;               // the seed's server serves up to five robots
  double track_spacing_m = 0.05;    // a path gets a new point only this far from its last one
  std::size_t max_track_points = 100000;  // per path; the oldest points are dropped
  // Throws std::invalid_argument naming the field: grid and sonar as their own Validate,
  // ladar_mount finite, max_robots in [1, 8], track_spacing_m finite and >= 0,
  // max_track_points >= 2.
  void Validate() const;
};

struct TrackPoint {
  double x_m = 0;
  double y_m = 0;
  std::int64_t stamp_ns = 0;
};

// One robot as the map knows it.
struct RobotTrack {
  std::string robot;
  // Positions by source (index = PositionSource), oldest first. The kCompass path stays empty.
  std::array<std::deque<TrackPoint>, kNumPositionSources> paths;
  // The robot's current pose, used for obstacle reports without their own pose: position from
  // the newest full-pose report (any source), heading from the newest of those and compass
  // reports. Empty until the first full-pose report.
  std::optional<Pose2D> pose;
  std::int64_t position_stamp_ns = 0;
  std::int64_t heading_stamp_ns = 0;
  // Newest stamp per source, for the stale check; empty before that source's first report.
  std::array<std::optional<std::int64_t>, kNumPositionSources> newest_stamp_ns;
  // Fused report counts by source.
  std::array<std::size_t, kNumPositionSources> position_reports{};
  std::array<std::size_t, kNumObstacleSources> obstacle_reports{};

  const std::deque<TrackPoint>& path(PositionSource s) const {
    return paths[static_cast<std::size_t>(s)];
  }
};

class SharedMap {
 public:
  // Throws std::invalid_argument when options are invalid.
  explicit SharedMap(const SharedMapOptions& options);

  // A position report older than the newest one from the same robot and source is kStale.
  ReportOutcome Add(const PositionReport& report);
  ReportOutcome Add(const SonarReport& report);
  ReportOutcome Add(const LadarReport& report);

  const SharedMapOptions& options() const { return options_; }
  const OccupancyGrid& grid() const { return grid_; }
  // Robots in the order of their first accepted report; at most options().max_robots.
  const std::vector<RobotTrack>& tracks() const { return tracks_; }
  // nullptr for a robot the map has not accepted; otherwise valid for the map's lifetime.
  const RobotTrack* FindTrack(std::string_view robot) const;

 private:
  RobotTrack* FindOrAddTrack(const std::string& robot);
  ReportOutcome AddHeading(RobotTrack& track, const PositionReport& report);
  ReportOutcome AddFullPose(RobotTrack& track, const PositionReport& report);
  void AppendToPath(std::deque<TrackPoint>& path, const PositionReport& report) const;
  // The obstacle report's pose, or the robot's current one; empty when neither exists.
  std::optional<Pose2D> ObservationPose(const RobotTrack& track,
                                        const std::optional<Pose2D>& reported) const;
  void Apply(const Footprint& footprint);

  SharedMapOptions options_;
  OccupancyGrid grid_;
  std::vector<RobotTrack> tracks_;
};

}  // namespace overwatch::map
