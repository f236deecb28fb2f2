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
    : options_(options), sonar_(options.robot.sonar) {}

void WorldModel::Update(const Inputs& inputs) {
  now_ns_ = inputs.now_ns;
  for (FrameRecord& record : frames_) record.fresh = false;
  if (inputs.odometry) UpdatePose(*inputs.odometry);
  if (inputs.compass_yaw_rad) UpdateCompass(*inputs.compass_yaw_rad);
  if (inputs.sonar) sonar_.Update(*inputs.sonar, now_ns_);
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    const auto& frame = inputs.frames[static_cast<std::size_t>(camera)];
    if (frame && !frame->rgb.empty()) UpdateFrame(camera, *frame);
  }
}

void WorldModel::UpdatePose(const Odometry2D& odometry) {
  if (has_pose_) endpoint_.Predict((odometry.pose.position() - pose_.position()).norm());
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

void WorldModel::SetCompanionBearing(double absolute_rad) {
  companion_bearing_rad_ = absolute_rad;
  companion_report_ns_ = now_ns_;
}

void WorldModel::SetCompanionRange(double range_m) {
  companion_range_m_ = range_m;
  companion_report_ns_ = now_ns_;
}

std::optional<Eigen::Vector2d> WorldModel::CompanionPosition() const {
  if (!companion_bearing_rad_ || !companion_range_m_ || !endpoint() || !has_compass_) {
    return std::nullopt;
  }
  const double toward_endpoint = ToOdom(*companion_bearing_rad_);
  return *endpoint() - *companion_range_m_ *
                           Eigen::Vector2d(std::cos(toward_endpoint), std::sin(toward_endpoint));
}

double WorldModel::SecondsSinceCompanionReport() const {
  return companion_report_ns_ ? Seconds(now_ns_ - *companion_report_ns_) : kInf;
}

}  // namespace overwatch::behavior
