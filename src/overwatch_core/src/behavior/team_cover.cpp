#include "overwatch/core/behavior/team_cover.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/behavior/motion.hpp"
#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

// Column where the endpoint estimate falls in a frame (may lie outside the image).
double PredictedBeaconX(const FrameRecord& frame, const WorldModel& world,
                        const robot::CameraConfig& calibration) {
  if (frame.beacon) return frame.beacon->x_px;
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (!endpoint) return 0.5 * frame.rgb.cols;
  const Eigen::Vector2d d = *endpoint - frame.pose.position;
  const double angle = vision::AngleDifference(std::atan2(d.y(), d.x()), frame.pose.yaw_rad);
  vision::CameraModel model;
  model.width_px = frame.rgb.cols;
  model.hfov_rad = calibration.hfov_rad;
  return vision::AngleToPixel(std::clamp(angle, -1.5, 1.5), model);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0 ? std::clamp(d.dot(p - a) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

}  // namespace

std::vector<CoverPiece> PiecesInFrame(const FrameRecord& frame, const WorldModel& world,
                                      const robot::CameraConfig& calibration) {
  return FindCoverPieces(frame.rgb, frame.pose, calibration,
                         PredictedBeaconX(frame, world, calibration));
}

map::CoverSighting ToSighting(const CoverPiece& piece, const CameraPose& camera,
                              const std::string& robot, std::int64_t stamp_ns) {
  map::CoverSighting s;
  s.robot = robot;
  s.stamp_ns = stamp_ns;
  s.a = piece.near_end;
  s.b = piece.far_end;
  s.a_cut = piece.near_end_cut;
  s.b_cut = piece.far_end_cut;
  s.range_m = DistanceToSegment(camera.position, piece.near_end, piece.far_end);
  return s;
}

TeamCover::TeamCover(const BehaviorOptions& options)
    : enabled_(options.share_cover), robot_(options.robot_name) {}

void TeamCover::Receive(const std::vector<map::CoverSighting>& sightings) {
  if (!enabled_) return;
  for (const map::CoverSighting& s : sightings) fusion_.Add(s);
}

void TeamCover::Own(const std::vector<CoverPiece>& pieces, const FrameRecord& frame) {
  if (!enabled_) return;
  for (const CoverPiece& piece : pieces) {
    const map::CoverSighting s = ToSighting(piece, frame.pose, robot_, frame.stamp_ns);
    if (fusion_.Add(s) == map::CoverOutcome::kFused) outbox_.push_back(s);
  }
}

void TeamCover::Watch(const WorldModel& world, const robot::CameraConfig& calibration) {
  if (!enabled_ || !IsStill(world)) return;
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    const FrameRecord* frame = world.frame(camera);
    auto& last = last_watch_ns_[static_cast<std::size_t>(camera)];
    if (!frame || !frame->fresh) continue;
    if (last && world.now_ns() - *last < static_cast<std::int64_t>(kWatchPeriodS * 1e9)) continue;
    last = world.now_ns();
    Own(PiecesInFrame(*frame, world, calibration), *frame);
  }
}

std::vector<map::CoverSighting> TeamCover::TakeOutbox() {
  std::vector<map::CoverSighting> out;
  out.swap(outbox_);
  return out;
}

}  // namespace overwatch::behavior
