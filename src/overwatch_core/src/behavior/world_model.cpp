#include "overwatch/core/behavior/world_model.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kHistoryNs = 3'000'000'000;
constexpr double kCompassGain = 0.05;  // compass noise is white: average it

double Seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

WorldModel::WorldModel(const BehaviorOptions& options)
    : options_(options), sonar_(options.robot.sonar), obstacles_(options.robot.sonar) {}

void WorldModel::Update(const Inputs& inputs) {
  now_ns_ = inputs.now_ns;
  for (FrameRecord& record : frames_) record.fresh = false;
  if (inputs.odometry) UpdatePose(*inputs.odometry);
  if (inputs.compass_yaw_rad) UpdateCompass(*inputs.compass_yaw_rad);
  if (inputs.sonar) {
    sonar_.Update(*inputs.sonar, now_ns_);
    if (has_pose_) obstacles_.Update(*inputs.sonar, pose_, odometer_m_, now_ns_);
  }
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    const auto& frame = inputs.frames[static_cast<std::size_t>(camera)];
    if (frame && !frame->rgb.empty()) UpdateFrame(camera, *frame);
  }
}

void WorldModel::UpdatePose(const Odometry2D& odometry) {
  if (has_pose_) {
    const double moved = (odometry.pose.position() - pose_.position()).norm();
    endpoint_.Predict(moved);
    odometer_m_ += moved;
  }
  has_pose_ = true;
  pose_ = odometry.pose;
  velocity_ = odometry.velocity;
  history_.emplace_back(now_ns_, pose_);
  while (history_.size() > 2 && now_ns_ - history_.front().first > kHistoryNs) {
    history_.pop_front();
  }
}

void WorldModel::UpdateCompass(double compass_yaw_rad) {
  if (!has_pose_) return;
  const double offset = vision::WrapAngle(compass_yaw_rad - pose_.yaw_rad);
  if (!has_compass_) {
    has_compass_ = true;
    compass_offset_rad_ = offset;
    return;
  }
  compass_offset_rad_ = vision::WrapAngle(
      compass_offset_rad_ + kCompassGain * vision::AngleDifference(offset, compass_offset_rad_));
}

Pose2D WorldModel::PoseAt(std::int64_t stamp_ns) const {
  const std::pair<std::int64_t, Pose2D>* best = nullptr;
  for (const auto& entry : history_) {
    if (!best || std::llabs(entry.first - stamp_ns) < std::llabs(best->first - stamp_ns)) {
      best = &entry;
    }
  }
  return best ? best->second : pose_;
}

void WorldModel::UpdateFrame(int camera, const robot::CameraFrame& frame) {
  FrameRecord& record = frames_[static_cast<std::size_t>(camera)];
  record.rgb = frame.rgb;
  record.pan_rad = frame.pan_rad;
  record.stamp_ns = frame.stamp_ns;
  record.pose = CameraPoseAt(PoseAt(frame.stamp_ns), camera, frame.pan_rad, options_.robot.camera);
  record.beacon = SightBeacon(frame.rgb, options_.robot.camera.hfov_rad, options_.beacon_side_m);
  record.fresh = true;
  has_frame_[static_cast<std::size_t>(camera)] = true;
  if (!record.beacon || !has_pose_) return;
  const double bearing = vision::WrapAngle(record.pose.yaw_rad + record.beacon->angle_rad);
  if (endpoint_.Observe(record.pose.position, bearing, record.beacon->range_m,
                        record.beacon->size_clipped)) {
    last_beacon_ns_ = now_ns_;
    if (!record.beacon->size_clipped) last_range_m_ = record.beacon->range_m;
  }
}

const FrameRecord* WorldModel::frame(int camera) const {
  if (camera < 0 || camera >= robot::kNumCameras || !has_frame_[static_cast<std::size_t>(camera)]) {
    return nullptr;
  }
  return &frames_[static_cast<std::size_t>(camera)];
}

std::optional<double> WorldModel::EndpointRange() const {
  if (!endpoint()) return std::nullopt;
  return DistanceTo(*endpoint());
}

std::optional<double> WorldModel::EndpointBearingBody() const {
  if (!endpoint()) return std::nullopt;
  return BearingBody(*endpoint());
}

double WorldModel::SecondsSinceBeacon() const {
  return last_beacon_ns_ ? Seconds(now_ns_ - *last_beacon_ns_) : kInf;
}

double WorldModel::BearingBody(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d d = point - pose_.position();
  return vision::AngleDifference(std::atan2(d.y(), d.x()), pose_.yaw_rad);
}

double WorldModel::DistanceTo(const Eigen::Vector2d& point) const {
  return (point - pose_.position()).norm();
}

double WorldModel::ToAbsolute(double odom_bearing_rad) const {
  return vision::WrapAngle(odom_bearing_rad + compass_offset_rad_);
}

double WorldModel::ToOdom(double absolute_bearing_rad) const {
  return vision::WrapAngle(absolute_bearing_rad - compass_offset_rad_);
}

void WorldModel::SetTeammateBearing(const std::string& name, double absolute_rad) {
  TeammateReport& report = teammates_[name];
  report.bearing_rad = absolute_rad;
  report.report_ns = now_ns_;
}

void WorldModel::SetTeammateRange(const std::string& name, double range_m) {
  TeammateReport& report = teammates_[name];
  report.range_m = range_m;
  report.report_ns = now_ns_;
}

bool WorldModel::OfferTeammateEndpoint(const Eigen::Vector2d& point) {
  return endpoint_.Seed(point, kBorrowedEndpointSigmaM);
}

void WorldModel::ForgetTeammate(const std::string& name) { teammates_.erase(name); }

std::vector<WorldModel::TeammateFix> WorldModel::TeammatePositions() const {
  std::vector<TeammateFix> fixes;
  if (!endpoint() || !has_compass_) return fixes;
  for (const auto& [name, report] : teammates_) {
    if (!report.bearing_rad || !report.range_m) continue;
    const double toward_endpoint = ToOdom(*report.bearing_rad);
    const Eigen::Vector2d at =
        *endpoint() -
        *report.range_m * Eigen::Vector2d(std::cos(toward_endpoint), std::sin(toward_endpoint));
    fixes.push_back({name, at, Seconds(now_ns_ - report.report_ns)});
  }
  return fixes;
}

std::optional<Eigen::Vector2d> WorldModel::CompanionPosition() const {
  std::optional<Eigen::Vector2d> nearest;
  for (const TeammateFix& fix : TeammatePositions()) {
    if (!nearest || DistanceTo(fix.position) < DistanceTo(*nearest)) nearest = fix.position;
  }
  return nearest;
}

}  // namespace overwatch::behavior
