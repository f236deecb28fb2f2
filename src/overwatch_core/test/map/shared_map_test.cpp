#include "overwatch/core/map/shared_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_scenes.hpp"

namespace overwatch::map {
namespace {

// The map of the tests: default grid and tracks, the ATRV-Jr sonar ring.
SharedMapOptions MapOptions() {
  SharedMapOptions o;
  o.sonar = scenes::AtrvJrSonarModel();
  return o;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PositionReport At(const std::string& robot, const Pose2D& pose, std::int64_t stamp_ns,
                  PositionSource source = PositionSource::kOdometry) {
  return PositionReport{robot, source, stamp_ns, pose};
}

SonarReport RingAt(const std::string& robot, const Pose2D& pose, double wall_m,
                   std::optional<Pose2D> reported) {
  return SonarReport{robot, 0, reported,
                     scenes::SonarRingFacing(pose, scenes::WallAhead(pose, wall_m))};
}

// round(100 p) of the cell at each world point, -1 unknown, -2 outside the grid.
std::vector<int> OccupancyAt(const SharedMap& map, const std::vector<Eigen::Vector2d>& points) {
  const std::vector<std::int8_t> data = map.grid().ToOccupancyData();
  std::vector<int> values;
  for (const Eigen::Vector2d& p : points) {
    const auto cell = map.grid().CellOf(p);
    values.push_back(cell ? data[cell->x + cell->y * map.grid().width()] : -2);
  }
  return values;
}

int Occupancy(const SharedMap& map, const Eigen::Vector2d& p) { return OccupancyAt(map, {p})[0]; }

// A LADAR scan of a wall distance_m ahead of the sensor at pose.
robot::LadarScan ScanOfWall(const Pose2D& pose, double distance_m) {
  return scenes::LadarScanFacing(pose, scenes::WallAhead(pose, distance_m));
}

bool SameGrid(const OccupancyGrid& a, const OccupancyGrid& b) {
  return cv::countNonZero(a.log_odds() != b.log_odds()) == 0 &&
         cv::countNonZero(a.known() != b.known()) == 0;
}

TEST(SharedMap, FiveRobotsEachMapTheirOwnWall) {
  SharedMap map{MapOptions()};
  std::vector<Pose2D> poses;
  for (int i = 0; i < 5; ++i) {
    poses.push_back(Pose2D{-7.0 + 3.5 * i + 0.01, -3.03, M_PI / 2});
    const std::string name = "r" + std::to_string(i + 1);
    ASSERT_EQ(map.Add(At(name, poses.back(), 1)), ReportOutcome::kFused);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(map.Add(RingAt(name, poses.back(), 1.52, std::nullopt)), ReportOutcome::kFused);
    }
  }
  ASSERT_EQ(map.tracks().size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(map.tracks()[i].robot, "r" + std::to_string(i + 1));
    EXPECT_EQ(map.tracks()[i].obstacle_reports[static_cast<int>(ObstacleSource::kSonar)], 3u);
    const std::vector<int> v =
        OccupancyAt(map, {scenes::Ahead(poses[i], 1.52), scenes::Ahead(poses[i], 0.9)});
    EXPECT_GT(v[0], 50) << "robot " << i;
    EXPECT_LT(v[1], 50) << "robot " << i;
    EXPECT_GE(v[1], 0) << "robot " << i;
  }
  // A sixth robot is turned away and changes nothing.
  const OccupancyGrid before = map.grid();
  EXPECT_EQ(map.Add(At("r6", Pose2D{0, 5, 0}, 1)), ReportOutcome::kTooManyRobots);
  EXPECT_EQ(map.Add(RingAt("r6", Pose2D{0, 5, 0}, 1.0, Pose2D{0, 5, 0})),
            ReportOutcome::kTooManyRobots);
  EXPECT_EQ(map.tracks().size(), 5u);
  EXPECT_EQ(map.FindTrack("r6"), nullptr);
  EXPECT_TRUE(SameGrid(before, map.grid()));
}

TEST(SharedMap, ObstacleReportWithoutPoseUsesTheLatestPosition) {
  const Pose2D pose{0.51, 0.47, 0.4};
  SharedMap explicit_pose{MapOptions()}, latest_pose{MapOptions()};
  ASSERT_EQ(explicit_pose.Add(RingAt("r4", pose, 1.8, pose)), ReportOutcome::kFused);
  ASSERT_EQ(latest_pose.Add(At("r4", Pose2D{9, 9, 0}, 1)), ReportOutcome::kFused);
  ASSERT_EQ(latest_pose.Add(At("r4", pose, 2)), ReportOutcome::kFused);
  ASSERT_EQ(latest_pose.Add(RingAt("r4", pose, 1.8, std::nullopt)), ReportOutcome::kFused);
  EXPECT_TRUE(SameGrid(explicit_pose.grid(), latest_pose.grid()));
}

TEST(SharedMap, ObstacleReportWithNoPoseAtAllIsDropped) {
  SharedMap map{MapOptions()};
  EXPECT_EQ(map.Add(RingAt("r4", Pose2D{}, 1.0, std::nullopt)), ReportOutcome::kNoPose);
  LadarReport ladar{"r4", 0, std::nullopt, ScanOfWall(Pose2D{}, 1)};
  EXPECT_EQ(map.Add(ladar), ReportOutcome::kNoPose);
  EXPECT_TRUE(map.tracks().empty());
  EXPECT_EQ(cv::countNonZero(map.grid().known()), 0);
}

TEST(SharedMap, LadarReportsUseTheMount) {
  SharedMapOptions options = MapOptions();
  options.ladar_mount = Pose2D{0.3, 0.0, 0.0};
  SharedMap map(options);
  const Pose2D robot{0.01, 0.01, 0};
  const Pose2D sensor{0.31, 0.01, 0};
  // The scan is taken from the sensor: the wall 1.5 m ahead of the sensor is at x = 1.81.
  LadarReport report{"r4", 0, robot, ScanOfWall(sensor, 1.5)};
  ASSERT_EQ(map.Add(report), ReportOutcome::kFused);
  EXPECT_GT(Occupancy(map, {1.81, 0.01}), 50);
  EXPECT_LT(Occupancy(map, {1.5, 0.01}), 50);
  EXPECT_EQ(map.FindTrack("r4")->obstacle_reports[static_cast<int>(ObstacleSource::kLadar)], 1u);
}

TEST(SharedMap, InvalidReportsAreDropped) {
  SharedMap map{MapOptions()};
  EXPECT_EQ(map.Add(At("", Pose2D{}, 1)), ReportOutcome::kInvalid);
  EXPECT_EQ(map.Add(At("r4", Pose2D{kNaN, 0, 0}, 1)), ReportOutcome::kInvalid);
  EXPECT_EQ(map.Add(RingAt("r4", Pose2D{}, 1.0, Pose2D{0, 0, kNaN})), ReportOutcome::kInvalid);
  LadarReport ladar{"r4", 0, Pose2D{}, ScanOfWall(Pose2D{}, 1)};
  ladar.scan.range_max_m = 0;
  EXPECT_EQ(map.Add(ladar), ReportOutcome::kInvalid);
  ladar.scan.range_max_m = 8;
  ladar.scan.angle_increment_rad = kNaN;
  EXPECT_EQ(map.Add(ladar), ReportOutcome::kInvalid);
  EXPECT_TRUE(map.tracks().empty());
}

TEST(SharedMap, TracksArePerSourceWithSpacingAndALimit) {
  SharedMapOptions options = MapOptions();
  options.track_spacing_m = 0.045;
  options.max_track_points = 6;
  SharedMap map(options);
  for (int k = 0; k < 10; ++k) {
    map.Add(At("r4", Pose2D{0.1 * k, 0, 0}, k));                       // 0.1 m apart
    map.Add(At("r4", Pose2D{0.01 * k, 1, 0}, k, PositionSource::kGps));  // 0.01 m apart
  }
  const RobotTrack& track = *map.FindTrack("r4");
  const auto& odometry = track.path(PositionSource::kOdometry);
  ASSERT_EQ(odometry.size(), 6u);  // the oldest four dropped
  EXPECT_NEAR(odometry.front().x_m, 0.4, 1e-12);
  EXPECT_NEAR(odometry.back().x_m, 0.9, 1e-12);
  EXPECT_EQ(odometry.back().stamp_ns, 9);
  const auto& gps = track.path(PositionSource::kGps);
  ASSERT_EQ(gps.size(), 2u);  // 0.00 and 0.05 (the first one at least 4.5 cm away)
  EXPECT_NEAR(gps.back().x_m, 0.05, 1e-12);
  EXPECT_EQ(track.position_reports[static_cast<int>(PositionSource::kOdometry)], 10u);
  EXPECT_EQ(track.position_reports[static_cast<int>(PositionSource::kGps)], 10u);
  EXPECT_TRUE(track.path(PositionSource::kInu).empty());
  // The current pose is the newest: GPS and odometry both at stamp 9, GPS came last.
  EXPECT_NEAR(track.pose->y_m, 1.0, 1e-12);
}

TEST(SharedMap, StaleReportsArePerSource) {
  SharedMap map{MapOptions()};
  ASSERT_EQ(map.Add(At("r4", Pose2D{1, 0, 0}, 100)), ReportOutcome::kFused);
  EXPECT_EQ(map.Add(At("r4", Pose2D{2, 0, 0}, 50)), ReportOutcome::kStale);
  EXPECT_EQ(map.Add(At("r4", Pose2D{2, 0, 0}, 50, PositionSource::kInu)), ReportOutcome::kFused);
  const RobotTrack& track = *map.FindTrack("r4");
  EXPECT_EQ(track.path(PositionSource::kOdometry).size(), 1u);
  EXPECT_NEAR(track.pose->x_m, 1.0, 1e-12);  // the INU report is older than the position held
  EXPECT_EQ(map.Add(At("r4", Pose2D{3, 0, 0}, 100)), ReportOutcome::kFused);  // same stamp: ok
}

TEST(SharedMap, CompassGivesHeadingOnly) {
  SharedMap map{MapOptions()};
  EXPECT_EQ(map.Add(At("r4", Pose2D{5, 5, 1.0}, 1, PositionSource::kCompass)),
            ReportOutcome::kNoPose);
  ASSERT_EQ(map.Add(At("r4", Pose2D{1, 2, 0.0}, 2)), ReportOutcome::kFused);
  ASSERT_EQ(map.Add(At("r4", Pose2D{5, 5, 4.0}, 3, PositionSource::kCompass)),
            ReportOutcome::kFused);
  const RobotTrack& track = *map.FindTrack("r4");
  EXPECT_NEAR(track.pose->x_m, 1.0, 1e-12);
  EXPECT_NEAR(track.pose->y_m, 2.0, 1e-12);
  EXPECT_NEAR(track.pose->yaw_rad, 4.0 - 2 * M_PI, 1e-12);
  EXPECT_TRUE(track.path(PositionSource::kCompass).empty());
  // Same stamp as the compass reading: the later report wins.
  ASSERT_EQ(map.Add(At("r4", Pose2D{1.5, 2, 0.2}, 3)), ReportOutcome::kFused);
  EXPECT_NEAR(track.pose->yaw_rad, 0.2, 1e-12);
  // An odometry report older than the compass reading moves the robot but keeps the heading.
  ASSERT_EQ(map.Add(At("r4", Pose2D{5, 5, 1.0}, 10, PositionSource::kCompass)),
            ReportOutcome::kFused);
  ASSERT_EQ(map.Add(At("r4", Pose2D{1.7, 2, 0.3}, 5)), ReportOutcome::kFused);
  EXPECT_NEAR(track.pose->x_m, 1.7, 1e-12);
  EXPECT_NEAR(track.pose->yaw_rad, 1.0, 1e-12);
}

TEST(SharedMap, NamesEveryOutcome) {
  EXPECT_EQ(to_string(ReportOutcome::kFused), "fused");
  EXPECT_EQ(to_string(ReportOutcome::kNoPose), "no_pose");
  EXPECT_EQ(to_string(ReportOutcome::kStale), "stale");
  EXPECT_EQ(to_string(ReportOutcome::kTooManyRobots), "too_many_robots");
  EXPECT_EQ(to_string(ReportOutcome::kInvalid), "invalid");
  EXPECT_EQ(to_string(PositionSource::kOdometry), "odometry");
  EXPECT_EQ(to_string(PositionSource::kGps), "gps");
  EXPECT_EQ(to_string(PositionSource::kInu), "inu");
  EXPECT_EQ(to_string(PositionSource::kCompass), "compass");
  EXPECT_EQ(to_string(ObstacleSource::kSonar), "sonar");
  EXPECT_EQ(to_string(ObstacleSource::kLadar), "ladar");
}

TEST(SharedMapOptions, RejectsBadValuesNamingTheField) {
  auto rejects = [](const SharedMapOptions& o, const char* field) {
    EXPECT_THAT([&] { SharedMap map(o); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(field)));
  };
  SharedMapOptions o = MapOptions();
  o.max_robots = 0;
  rejects(o, "max_robots");
  o.max_robots = 9;
  rejects(o, "max_robots");
  o = MapOptions();
  o.track_spacing_m = -0.1;
  rejects(o, "track_spacing_m");
  o = MapOptions();
  o.track_spacing_m = kNaN;
  rejects(o, "track_spacing_m");
  o = MapOptions();
  o.max_track_points = 1;
  rejects(o, "max_track_points");
  o = MapOptions();
  o.ladar_mount.yaw_rad = kNaN;
  rejects(o, "ladar_mount");
  o = MapOptions();
  o.grid.resolution_m = -1;
  rejects(o, "resolution_m");
  o = MapOptions();
  o.sonar.layout.beam_width_rad = 4;
  rejects(o, "beam_width_rad");
  EXPECT_NO_THROW(SharedMap{MapOptions()});
}

}  // namespace
}  // namespace overwatch::map
