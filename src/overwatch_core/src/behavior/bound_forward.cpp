#include "overwatch/core/behavior/bound_forward.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/behavior/cover_sighting.hpp"
#include "overwatch/core/behavior/eyes.hpp"
#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kScanPanToleranceRad = 0.03;
constexpr double kRefineMaxRangeM = 4.0;   // later sightings closer than this replace the wall
constexpr double kRefineMatchM = 1.0;      // a sighting is the same wall if its near end is this close
constexpr double kRefineMaxTurnRadps = 0.3;

// Column where the endpoint estimate falls in a frame (may lie outside the image).
double PredictedBeaconX(const FrameRecord& frame, const WorldModel& world,
                        const CameraCalibration& calibration) {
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

std::vector<WallSegment> WallsIn(const FrameRecord& frame, const WorldModel& world,
                                 const CameraCalibration& calibration) {
  std::vector<WallSegment> walls;
  const double beacon_x = PredictedBeaconX(frame, world, calibration);
  for (const CoverPiece& piece : FindCoverPieces(frame.rgb, frame.pose, calibration, beacon_x)) {
    walls.push_back({piece.near_end, piece.far_end});
  }
  return walls;
}

}  // namespace

std::string_view to_string(BoundPhase p) {
  switch (p) {
    case BoundPhase::kIntoOpen: return "INTO_OPEN";
    case BoundPhase::kOrient: return "ORIENT";
    case BoundPhase::kScan: return "SCAN";
    case BoundPhase::kToWall: return "TO_WALL";
    case BoundPhase::kRotate: return "ROTATE_INTO_WALL";
    case BoundPhase::kToWaypoint: return "TO_WAYPOINT";
    case BoundPhase::kFinished: return "FINISHED";
  }
  return "UNKNOWN";
}

std::string_view to_string(BoundOutcome o) {
  switch (o) {
    case BoundOutcome::kRunning: return "RUNNING";
    case BoundOutcome::kReachedCover: return "REACHED_COVER";
    case BoundOutcome::kReachedEndpoint: return "REACHED_ENDPOINT";
    case BoundOutcome::kProblem: return "PROBLEM";
  }
  return "UNKNOWN";
}

BoundForward::BoundForward(const BehaviorOptions& options) : options_(options) {}

void BoundForward::Start(const BoundRequest& request, const WorldModel& world) {
  request_ = request;
  outcome_ = BoundOutcome::kRunning;
  hurry_ = false;
  cover_.reset();
  walls_.clear();
  Enter(BoundPhase::kIntoOpen, world);
}

void BoundForward::Enter(BoundPhase phase, const WorldModel& world) {
  phase_ = phase;
  phase_start_ns_ = world.now_ns();
  switch (phase) {
    case BoundPhase::kIntoOpen:
      into_open_.Start(world);
      break;
    case BoundPhase::kOrient:
      if (world.endpoint()) orient_.StartFacing(*world.endpoint(), world.now_ns());
      break;
    case BoundPhase::kScan:
      scanned_ = {};
      break;
    case BoundPhase::kToWall:
      to_wall_.Start(*cover_, world);
      break;
    case BoundPhase::kRotate:
      rotate_.Start(cover_->face_heading_rad, cover_->wall_on_left, world.now_ns());
      break;
    case BoundPhase::kToWaypoint:
      to_waypoint_.Start(request_.side, world);
      break;
    case BoundPhase::kFinished:
      break;
  }
}

std::array<double, kNumCameras> BoundForward::ScanPans(const WorldModel& world) const {
  const double centre = KeepEyesOnWaypoint(world, 0, options_.camera).value_or(0.0);
  const CameraCalibration& c = options_.camera;
  return {std::clamp(centre + options_.scan_pan_offset_rad, c.pan_min_rad, c.pan_max_rad),
          std::clamp(centre - options_.scan_pan_offset_rad, c.pan_min_rad, c.pan_max_rad)};
}

std::array<double, kNumCameras> BoundForward::Pans(const WorldModel& world) const {
  if (phase_ == BoundPhase::kScan) return ScanPans(world);
  const double eyes = KeepEyesOnWaypoint(world, 0, options_.camera).value_or(0.0);
  double wall = eyes;
  if (cover_ && (phase_ == BoundPhase::kToWall || phase_ == BoundPhase::kRotate)) {
    wall = PanToward(world, 0.5 * (cover_->wall.near + cover_->goal), 1, options_.camera);
  }
  return {eyes, wall};
}

void BoundForward::CollectScan(const WorldModel& world) {
  const std::array<double, kNumCameras> pans = ScanPans(world);
  if (!IsStill(world)) return;
  for (int camera = 0; camera < kNumCameras; ++camera) {
    auto& done = scanned_[static_cast<std::size_t>(camera)];
    if (done || !FreshFrameAt(world, camera, pans[static_cast<std::size_t>(camera)],
                              kScanPanToleranceRad)) {
      continue;
    }
    done = true;
    const std::vector<WallSegment> seen = WallsIn(*world.frame(camera), world, options_.camera);
    walls_.insert(walls_.end(), seen.begin(), seen.end());
  }
}

void BoundForward::FinishScan(const WorldModel& world) {
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (endpoint) {
    cover_ = ChooseCover(walls_, world.pose().position(), *endpoint, request_.companion,
                         CoverChoiceOptions::From(options_));
  }
  Enter(cover_ ? BoundPhase::kToWall : BoundPhase::kToWaypoint, world);
}

void BoundForward::RefineCover(const WorldModel& world) {
  const FrameRecord* frame = world.frame(1);
  if (!frame || !frame->fresh || !cover_ || !world.endpoint() ||
      std::abs(world.velocity().angular_radps) > kRefineMaxTurnRadps) {
    return;
  }
  for (const WallSegment& wall : WallsIn(*frame, world, options_.camera)) {
    const bool close = world.DistanceTo(wall.near) < kRefineMaxRangeM;
    const bool same = (wall.near - cover_->wall.near).norm() < kRefineMatchM;
    if (!close || !same) continue;
    const std::optional<CoverGoal> goal =
        GoalBeside(wall, world.pose().position(), *world.endpoint(),
                   CoverChoiceOptions::From(options_));
    if (goal && (goal->goal - cover_->goal).norm() < kRefineMatchM) {
      cover_ = goal;
      to_wall_.UpdateGoal(*goal);
    }
    return;
  }
}

RoutineStep BoundForward::StepPhase(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  switch (phase_) {
    case BoundPhase::kIntoOpen: {
      const RoutineStep step = into_open_.Step(ctx);
      if (step.status != RoutineStatus::kRunning) Enter(BoundPhase::kOrient, world);
      return step;
    }
    case BoundPhase::kOrient: {
      const RoutineStep step = orient_.Step(ctx);
      if (step.status != RoutineStatus::kRunning) {
        Enter(request_.solo ? BoundPhase::kToWaypoint : BoundPhase::kScan, world);
      }
      return step;
    }
    case BoundPhase::kScan: {
      CollectScan(world);
      const bool complete = scanned_[0] && scanned_[1];
      const bool hurried = hurry_ && (scanned_[0] || scanned_[1]);
      if (complete || hurried || ElapsedS(phase_start_ns_, world.now_ns()) > kScanTimeoutS) {
        FinishScan(world);
      }
      return {{}, RoutineStatus::kRunning};
    }
    case BoundPhase::kToWall: {
      RefineCover(world);
      const RoutineStep step = to_wall_.Step(ctx);
      if (step.status == RoutineStatus::kDone) Enter(BoundPhase::kRotate, world);
      if (step.status == RoutineStatus::kFailed) outcome_ = BoundOutcome::kProblem;
      return step;
    }
    case BoundPhase::kRotate: {
      const RoutineStep step = rotate_.Step(ctx);
      if (step.status != RoutineStatus::kRunning) outcome_ = BoundOutcome::kReachedCover;
      return step;
    }
    case BoundPhase::kToWaypoint: {
      const RoutineStep step = to_waypoint_.Step(ctx);
      if (step.status == RoutineStatus::kDone) outcome_ = BoundOutcome::kReachedEndpoint;
      if (step.status == RoutineStatus::kFailed) outcome_ = BoundOutcome::kProblem;
      return step;
    }
    case BoundPhase::kFinished:
      break;
  }
  return {{}, RoutineStatus::kDone};
}

BoundStep BoundForward::Step(const DriveContext& ctx) {
  BoundStep out;
  if (phase_ != BoundPhase::kFinished) {
    const RoutineStep step = StepPhase(ctx);
    out.cmd = step.cmd;
    if (outcome_ != BoundOutcome::kRunning) {
      out.cmd = {};
      phase_ = BoundPhase::kFinished;
    }
  }
  out.outcome = outcome_;
  out.pan_rad = Pans(ctx.world);
  const bool wall_camera = phase_ == BoundPhase::kScan || phase_ == BoundPhase::kToWall;
  out.want_frames = {true, wall_camera};
  return out;
}

}  // namespace overwatch::behavior
