#pragma once
// What the behavior believes about itself and its surroundings, built only from its Inputs:
// odometry pose (the navigation frame: locally consistent, drifts slowly), the compass offset
// that turns odometry bearings into absolute ones for messages, the sonar view, the endpoint
// estimate and the newest frame of each camera with its beacon sighting, and the teammates'
// last reported position. No ground truth.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <opencv2/core.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/core/behavior/beacon_sighting.hpp"
#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/camera_geometry.hpp"
#include "overwatch/core/behavior/endpoint_tracker.hpp"
#include "overwatch/core/behavior/obstacle_memory.hpp"
#include "overwatch/core/behavior/sonar_view.hpp"

namespace overwatch::behavior {

// A camera's newest frame, with where the camera was when it was taken (odometry frame).
struct FrameRecord {
  cv::Mat rgb;  // CV_8UC3 RGB; shares the runner's buffer
  CameraPose pose;
  double pan_rad = 0;
  std::int64_t stamp_ns = 0;
  std::optional<BeaconSighting> beacon;
  bool fresh = false;  // arrived in the current Step
};

class WorldModel {
 public:
  explicit WorldModel(const BehaviorOptions& options);

  void Update(const Inputs& inputs);

  std::int64_t now_ns() const { return now_ns_; }
  bool has_pose() const { return has_pose_; }
  const Pose2D& pose() const { return pose_; }
  const Twist2D& velocity() const { return velocity_; }
  const SonarView& sonar() const { return sonar_; }
  // Recent echoes in the odometry frame (the safety layer's input).
  const ObstacleMemory& obstacles() const { return obstacles_; }
  // Newest frame of camera 0 or 1; nullptr before the first.
  const FrameRecord* frame(int camera) const;

  // Endpoint in the odometry frame and as seen from the robot's centre.
  std::optional<Eigen::Vector2d> endpoint() const { return endpoint_.position(); }
  double endpoint_sigma_m() const { return endpoint_.sigma_m(); }
  int endpoint_sightings() const { return endpoint_.sightings(); }
  std::optional<double> EndpointRange() const;
  std::optional<double> EndpointBearingBody() const;  // relative to the heading, wrapped
  // Seconds since any camera last saw the beacon; +infinity if never.
  double SecondsSinceBeacon() const;
  std::optional<double> last_sighting_range_m() const { return last_range_m_; }

  // Body-frame bearing and distance of an odometry-frame point.
  double BearingBody(const Eigen::Vector2d& point) const;
  double DistanceTo(const Eigen::Vector2d& point) const;

  // Absolute (compass) bearing of an odometry-frame bearing, and back.
  double ToAbsolute(double odom_bearing_rad) const;
  double ToOdom(double absolute_bearing_rad) const;
  bool has_compass() const { return has_compass_; }

  // A teammate's report: absolute bearing from it to the endpoint and its range.
  void SetTeammateBearing(const std::string& name, double absolute_rad);
  void SetTeammateRange(const std::string& name, double range_m);
  // A teammate's ENDPOINT: its estimate from its own sightings, in the arena frame both
  // odometries start in. Taken as this robot's estimate only while it has no sighting of its
  // own (it never saw the beacon), as a prior of kBorrowedEndpointSigmaM that its own
  // sightings refine; a newer ENDPOINT replaces the last (the teammate's estimate improves as
  // it nears the beacon). Returns whether it was taken.
  bool OfferTeammateEndpoint(const Eigen::Vector2d& point);
  // Two robots' odometry disagree by up to 0.5 m over a mission (measured over DDS on trio,
  // docs/mapping.md); twice that.
  static constexpr double kBorrowedEndpointSigmaM = 1.0;
  // True while the estimate is a teammate's, not yet refined by an own sighting.
  bool endpoint_borrowed() const { return endpoint() && endpoint_sightings() == 0; }
  // A teammate leaving the team (lost): its report is forgotten.
  void ForgetTeammate(const std::string& name);
  struct TeammateFix {
    std::string name;
    Eigen::Vector2d position;  // this robot's odometry frame
    double age_s = 0;          // since its newest report
  };
  // Where the reports put every teammate with a full report, by name; empty without an
  // endpoint estimate or compass.
  std::vector<TeammateFix> TeammatePositions() const;
  // The nearest of those (a pair's companion), or empty.
  std::optional<Eigen::Vector2d> CompanionPosition() const;

 private:
  void UpdatePose(const Odometry2D& odometry);
  void UpdateCompass(double compass_yaw_rad);
  void UpdateFrame(int camera, const robot::CameraFrame& frame);
  Pose2D PoseAt(std::int64_t stamp_ns) const;

  const BehaviorOptions& options_;
  std::int64_t now_ns_ = 0;
  bool has_pose_ = false;
  Pose2D pose_;
  Twist2D velocity_;
  std::deque<std::pair<std::int64_t, Pose2D>> history_;
  bool has_compass_ = false;
  double compass_offset_rad_ = 0;  // compass yaw - odometry yaw
  SonarView sonar_;
  ObstacleMemory obstacles_;
  double odometer_m_ = 0;  // distance driven by odometry
  EndpointTracker endpoint_;
  std::optional<std::int64_t> last_beacon_ns_;
  std::optional<double> last_range_m_;
  std::array<FrameRecord, robot::kNumCameras> frames_;
  std::array<bool, robot::kNumCameras> has_frame_{};
  struct TeammateReport {
    std::optional<double> bearing_rad;
    std::optional<double> range_m;
    std::int64_t report_ns = 0;
  };
  std::map<std::string, TeammateReport> teammates_;
};

}  // namespace overwatch::behavior
