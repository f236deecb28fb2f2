#include "test_world.hpp"

#include <cmath>
#include <limits>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const cv::Vec3b kYellow(235, 205, 40);
const cv::Vec3b kGrey(150, 150, 150);
const cv::Vec3b kFloor(118, 110, 100);
const cv::Vec3b kCeiling(205, 205, 210);
const cv::Vec3b kRed(215, 35, 35);
const cv::Vec3b kBlue(35, 55, 210);

// Ray parameter t (distance along the unit ray) where it meets segment [a, b], and the position
// along the segment in [0, 1].
std::optional<std::pair<double, double>> Hit(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                             const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d s = b - a;
  const double denom = d.x() * s.y() - d.y() * s.x();
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const Eigen::Vector2d w = a - o;
  const double t = (w.x() * s.y() - w.y() * s.x()) / denom;
  const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
  if (t <= 1e-9 || u < 0 || u > 1) return std::nullopt;
  return std::make_pair(t, u);
}

void PaintRows(cv::Mat& rgb, int x, double z0, double z1, double depth, double focal, double cam_h,
               const cv::Vec3b& colour) {
  const double cy = 0.5 * rgb.rows;
  const int y0 = static_cast<int>(std::ceil(cy - (z1 - cam_h) * focal / depth - 0.5));
  const int y1 = static_cast<int>(std::floor(cy - (z0 - cam_h) * focal / depth - 0.5));
  for (int y = std::max(0, y0); y <= std::min(rgb.rows - 1, y1); ++y) {
    rgb.at<cv::Vec3b>(y, x) = colour;
  }
}

}  // namespace

cv::Mat RenderScene(const TestScene& scene, const CameraPose& pose,
                    const robot::CameraConfig& calibration, int width_px, int height_px) {
  cv::Mat rgb(height_px, width_px, CV_8UC3);
  rgb.rowRange(0, height_px / 2).setTo(kCeiling);
  rgb.rowRange(height_px / 2, height_px).setTo(kFloor);
  const double focal = FocalPx(width_px, calibration.hfov_rad);
  for (int x = 0; x < width_px; ++x) {
    const double angle = ColumnAngle(x, width_px, calibration.hfov_rad);
    const Eigen::Vector2d dir(std::cos(pose.yaw_rad + angle), std::sin(pose.yaw_rad + angle));
    double best = kInf;
    const TestWall* wall = nullptr;
    for (const TestWall& w : scene.walls) {
      if (const auto h = Hit(pose.position, dir, w.a, w.b); h && h->first < best) {
        best = h->first;
        wall = &w;
      }
    }
    const double cosine = std::cos(angle);
    if (wall) {
      PaintRows(rgb, x, 0.0, scene.wall_height_m, best * cosine, focal, calibration.mount_height_m,
                wall->yellow ? kYellow : kGrey);
    }
    if (!scene.beacon) continue;
    const TestBeacon& b = *scene.beacon;
    const Eigen::Vector2d across(-std::sin(b.facing_rad), std::cos(b.facing_rad));
    const Eigen::Vector2d p0 = b.at - 0.5 * b.side_m * across;
    const auto h = Hit(pose.position, dir, p0, b.at + 0.5 * b.side_m * across);
    if (!h || h->first > best) continue;
    const double depth = h->first * cosine;
    const int column = std::min(3, static_cast<int>(h->second * 4));
    for (int row = 0; row < 4; ++row) {
      const double z1 = b.centre_height_m + 0.5 * b.side_m - row * b.side_m / 4;
      PaintRows(rgb, x, z1 - b.side_m / 4, z1, depth, focal, calibration.mount_height_m,
                (row + column) % 2 == 0 ? kRed : kBlue);
    }
  }
  return rgb;
}

TestWorld::TestWorld(TestScene scene, Pose2D start, const robot::RobotConfig& config)
    : scene_(std::move(scene)), pose_(start), calibration_(config.camera), sonar_(config.sonar) {}

double TestWorld::RayDistance(const Eigen::Vector2d& from, double yaw_rad) const {
  const Eigen::Vector2d dir(std::cos(yaw_rad), std::sin(yaw_rad));
  double best = kInf;
  for (const TestWall& w : scene_.walls) {
    if (const auto h = Hit(from, dir, w.a, w.b)) best = std::min(best, h->first);
  }
  return best;
}

Inputs TestWorld::Sense(const std::array<bool, robot::kNumCameras>& want, bool frames_due) {
  Inputs in;
  in.now_ns = now_ns_;
  in.odometry = Odometry2D{pose_, velocity_};
  in.compass_yaw_rad = pose_.yaw_rad;
  robot::SonarRing ring{};
  const double c = std::cos(pose_.yaw_rad);
  const double s = std::sin(pose_.yaw_rad);
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarMount& m = sonar_.mounts[static_cast<std::size_t>(i)];
    const Eigen::Vector2d at =
        pose_.position() + Eigen::Vector2d(c * m.x_m - s * m.y_m, s * m.x_m + c * m.y_m);
    double best = kInf;
    for (double k : {-0.5, -0.25, 0.0, 0.25, 0.5}) {
      best = std::min(best, RayDistance(at, pose_.yaw_rad + m.yaw_rad + k * sonar_.beam_width_rad));
    }
    ring[static_cast<std::size_t>(i)] = best < sonar_.max_range_m ? best : kInf;
  }
  in.sonar = ring;
  for (int camera = 0; frames_due && camera < robot::kNumCameras; ++camera) {
    if (!want[static_cast<std::size_t>(camera)]) continue;
    const double pan = pan_[static_cast<std::size_t>(camera)];
    const CameraPose pose = CameraPoseAt(pose_, camera, pan, calibration_);
    in.frames[static_cast<std::size_t>(camera)] =
        robot::CameraFrame{RenderScene(scene_, pose, calibration_), now_ns_, pan};
  }
  in.inbox = std::move(inbox);
  inbox.clear();
  return in;
}

void TestWorld::Apply(const Outputs& out, double dt_s) {
  pan_ = out.pan_cmd_rad;
  velocity_ = out.cmd_vel;
  const double mid_yaw = pose_.yaw_rad + 0.5 * velocity_.angular_radps * dt_s;
  pose_.x_m += velocity_.linear_mps * std::cos(mid_yaw) * dt_s;
  pose_.y_m += velocity_.linear_mps * std::sin(mid_yaw) * dt_s;
  pose_.yaw_rad = vision::WrapAngle(pose_.yaw_rad + velocity_.angular_radps * dt_s);
  now_ns_ += static_cast<std::int64_t>(std::llround(dt_s * 1e9));
}

}  // namespace overwatch::behavior::testing
