#include "overwatch/core/behavior/bound_forward.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/behavior/cover_sighting.hpp"
#include "overwatch/core/behavior/team_cover.hpp"
#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/core/behavior/eyes.hpp"
#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kScanPanToleranceRad = 0.03;
constexpr double kRefineMaxRangeM = 4.0;  // later sightings closer than this replace the wall
constexpr double kRefineMatchM = 1.0;  // a sighting is the same wall if its near end is this close
constexpr double kRefineMaxShiftM = 0.5;     // ...its goal moves less than this...
constexpr double kRefineMaxTurnCos = 0.966;  // ...and its direction turns by less than 15 degrees
constexpr double kRefineMaxTurnRadps = 0.3;

std::vector<WallSegment> WallsOf(const std::vector<CoverPiece>& pieces) {
  std::vector<WallSegment> walls;
  for (const CoverPiece& piece : pieces) walls.push_back({piece.near_end, piece.far_end});
  return walls;
}

}  // namespace

std::string_view to_string(BoundPhase p) {
  switch (p) {
    case BoundPhase::kIntoOpen:
      return "INTO_OPEN";
    case BoundPhase::kSearch:
      return "SEARCH";
    case BoundPhase::kOrient:
      return "ORIENT";
    case BoundPhase::kScan:
      return "SCAN";
    case BoundPhase::kToWall:
      return "TO_WALL";
    case BoundPhase::kRotate:
      return "ROTATE_INTO_WALL";
    case BoundPhase::kToWaypoint:
      return "TO_WAYPOINT";
    case BoundPhase::kRecover:
      return "RECOVER";
    case BoundPhase::kFinished:
      return "FINISHED";
  }
  return "UNKNOWN";
}

std::string_view to_string(BoundOutcome o) {
  switch (o) {
    case BoundOutcome::kRunning:
      return "RUNNING";
    case BoundOutcome::kReachedCover:
      return "REACHED_COVER";
    case BoundOutcome::kReachedEndpoint:
      return "REACHED_ENDPOINT";
    case BoundOutcome::kProblem:
      return "PROBLEM";
  }
  return "UNKNOWN";
}

WayPointSide ApproachSide(const WorldModel& world, WayPointSide fallback) {
  const std::optional<Eigen::Vector2d> companion = world.CompanionPosition();
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (!companion || !endpoint) return fallback;
  const Eigen::Vector2d to_end = *endpoint - world.pose().position();
  const Eigen::Vector2d to_companion = *companion - world.pose().position();
  const double cross = to_end.x() * to_companion.y() - to_end.y() * to_companion.x();
  return cross > 0 ? WayPointSide::kLeft : WayPointSide::kRight;
}

std::optional<EndSpot> BoundForward::TeamEndSpot(const WorldModel& world) const {
  if (request_.team_size < 3 || !world.endpoint()) return std::nullopt;
  std::vector<Eigen::Vector2d> teammates;
  for (const WorldModel::TeammateFix& mate : world.TeammatePositions()) {
    teammates.push_back(mate.position);
  }
  const Eigen::Vector2d self = world.pose().position();
  EndGeometry geometry;
  geometry.team_size = request_.team_size;
  geometry.radius_m = options_.endpoint_radius_m;
  geometry.body_radius_m = options_.robot.base.radius_m;
  if (options_.beacon_facing_rad && world.has_compass()) {
    geometry.facing_rad = world.ToOdom(*options_.beacon_facing_rad);
    geometry.side_room = options_.beacon_side_room;
  } else {
    geometry.facing_rad = FacingFromTeam(self, *world.endpoint(), teammates);
  }
  return ChooseEndSpot(self, *world.endpoint(), teammates, geometry);
}

BoundForward::BoundForward(const BehaviorOptions& options, TeamCover* team)
    : options_(options), team_(team), search_(options.robot.camera) {}

void BoundForward::Start(const BoundRequest& request, const WorldModel& world) {
  request_ = request;
  relocations_ = 0;
  recoveries_ = 0;
  confirming_ = false;
  outcome_ = BoundOutcome::kRunning;
  hurry_ = false;
  cover_.reset();
  walls_.clear();
  Enter(BoundPhase::kIntoOpen, world);
}

void BoundForward::Enter(BoundPhase phase, const WorldModel& world) {
  phase_ = phase;
  phase_start_ns_ = world.now_ns();
  stuck_.Reset(world);
  switch (phase) {
    case BoundPhase::kIntoOpen:
      into_open_.Start(world);
      break;
    case BoundPhase::kRecover:
      back_off_.Start(world, PathCorridorM(options_));
      break;
    case BoundPhase::kOrient:
      if (!world.endpoint()) return Enter(BoundPhase::kSearch, world);
      orient_.StartFacing(*world.endpoint(), world.now_ns());
      break;
    case BoundPhase::kSearch:
      search_sweeps_seen_ = search_.completed_sweeps();
      relocating_ = false;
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
      to_waypoint_.Start(ApproachSide(world, request_.fallback_side), world, TeamEndSpot(world));
      break;
    case BoundPhase::kFinished:
      break;
  }
}

std::array<double, robot::kNumCameras> BoundForward::ScanPans(const WorldModel& world) const {
  const double centre = KeepEyesOnWaypoint(world, 0, options_.robot.camera).value_or(0.0);
  const robot::CameraConfig& c = options_.robot.camera;
  return {std::clamp(centre + options_.scan_pan_offset_rad, c.pan_min_rad, c.pan_max_rad),
          std::clamp(centre - options_.scan_pan_offset_rad, c.pan_min_rad, c.pan_max_rad)};
}

std::array<double, robot::kNumCameras> BoundForward::Pans(const WorldModel& world) const {
  if (phase_ == BoundPhase::kScan) return ScanPans(world);
  if (phase_ == BoundPhase::kSearch) return search_pans_;
  const double eyes = KeepEyesOnWaypoint(world, 0, options_.robot.camera).value_or(0.0);
  double wall = eyes;
  if (cover_ && (phase_ == BoundPhase::kToWall || phase_ == BoundPhase::kRotate)) {
    wall = PanToward(world, 0.5 * (cover_->wall.near + cover_->goal), 1, options_.robot.camera);
  }
  return {eyes, wall};
}

void BoundForward::CollectScan(const WorldModel& world) {
  const std::array<double, robot::kNumCameras> pans = ScanPans(world);
  if (!IsStill(world)) return;
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    auto& done = scanned_[static_cast<std::size_t>(camera)];
    if (done || !FreshFrameAt(world, camera, pans[static_cast<std::size_t>(camera)],
                              kScanPanToleranceRad)) {
      continue;
    }
    done = true;
    const FrameRecord& frame = *world.frame(camera);
    const std::vector<CoverPiece> pieces = PiecesInFrame(frame, world, options_.robot.camera);
    const std::vector<WallSegment> seen = WallsOf(pieces);
    walls_.insert(walls_.end(), seen.begin(), seen.end());
    if (team_) team_->Own(pieces, frame);
  }
}

void BoundForward::FinishScan(const WorldModel& world) {
  const std::optional<Eigen::Vector2d> endpoint = world.endpoint();
  if (endpoint) {
    std::vector<Eigen::Vector2d> teammates;
    for (const WorldModel::TeammateFix& mate : world.TeammatePositions()) {
      teammates.push_back(mate.position);
    }
    const CoverChoiceOptions choice = CoverChoiceOptions::From(options_);
    CoverChoiceTrace& trace = choice_trace_.emplace();
    cover_ = team_ && team_->enabled()
                 ? ChooseCoverWithTeam(walls_, team_->segments(), world.pose().position(),
                                       *endpoint, teammates, choice, &trace)
                 : ChooseCover(walls_, world.pose().position(), *endpoint, teammates, choice,
                               &trace);
  }
  Enter(cover_ ? BoundPhase::kToWall : BoundPhase::kToWaypoint, world);
}

void BoundForward::RefineCover(const WorldModel& world) {
  const FrameRecord* frame = world.frame(1);
  if (!frame || !frame->fresh || !cover_ || !world.endpoint() ||
      std::abs(world.velocity().angular_radps) > kRefineMaxTurnRadps) {
    return;
  }
  for (const WallSegment& wall : WallsOf(PiecesInFrame(*frame, world, options_.robot.camera))) {
    const bool close = world.DistanceTo(wall.near) < kRefineMaxRangeM;
    const bool same = (wall.near - cover_->wall.near).norm() < kRefineMatchM;
    if (!close || !same) continue;
    const std::optional<CoverGoal> goal = GoalBeside(
        wall, world.pose().position(), *world.endpoint(), CoverChoiceOptions::From(options_));
    const Eigen::Vector2d old_dir = (cover_->wall.far - cover_->wall.near).normalized();
    const Eigen::Vector2d new_dir = (wall.far - wall.near).normalized();
    const bool parallel = std::abs(old_dir.dot(new_dir)) > kRefineMaxTurnCos;
    if (goal && parallel && (goal->goal - cover_->goal).norm() < kRefineMaxShiftM) {
      cover_ = goal;
      to_wall_.UpdateGoal(*goal);
    }
    return;
  }
}

void BoundForward::StartRelocation(const WorldModel& world) {
  // Toward the sonar that sees farthest (no echo counts as far), nearest to ahead on ties.
  double best_yaw = 0;
  double best_range = -1;
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarLayout& layout = world.sonar().layout();
    const double range = std::min(world.sonar().reading(i), layout.max_range_m);
    const double yaw = layout.mounts[static_cast<std::size_t>(i)].yaw_rad;
    if (range > best_range + 1e-6 ||
        (std::abs(range - best_range) <= 1e-6 && std::abs(yaw) < std::abs(best_yaw))) {
      best_range = range;
      best_yaw = yaw;
    }
  }
  relocating_ = true;
  relocate_turned_ = false;
  relocate_from_ = world.pose().position();
  relocate_turn_.StartHeading(vision::WrapAngle(world.pose().yaw_rad + best_yaw), world.now_ns());
}

RoutineStep BoundForward::StepSearch(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  search_pans_ = search_.Step(world);
  if (world.endpoint() && !(confirming_ && world.endpoint_borrowed())) {
    confirming_ = false;
    Enter(BoundPhase::kOrient, world);
    return {{}, RoutineStatus::kRunning};
  }
  if (!relocating_) {
    if (search_.completed_sweeps() == search_sweeps_seen_) return {{}, RoutineStatus::kRunning};
    if (++relocations_ > kMaxRelocations) return {{}, RoutineStatus::kFailed};
    StartRelocation(world);
  }
  if (!relocate_turned_) {
    const RoutineStep turn = relocate_turn_.Step(ctx);
    relocate_turned_ = turn.status != RoutineStatus::kRunning;
    if (!relocate_turned_) return turn;
  }
  const double ahead = world.sonar().MinInSector(-0.6, 0.6);
  const double driven = (world.pose().position() - relocate_from_).norm();
  if (driven >= kRelocateM || ahead <= ctx.options.open_clearance_m) {
    Enter(BoundPhase::kSearch, world);  // sweep again from here
    return {{}, RoutineStatus::kRunning};
  }
  const double speed = SpeedForClearance(ahead, ctx.options.open_clearance_m, ctx);
  return {SteerToward(0.0, speed, ctx), RoutineStatus::kRunning};
}

RoutineStep BoundForward::Watched(const RoutineStep& step, const WorldModel& world) {
  if (step.status != RoutineStatus::kRunning || phase_ == BoundPhase::kRecover) return step;
  if (!stuck_.Update(world)) return step;
  stuck_in_ = phase_;
  Enter(BoundPhase::kRecover, world);
  return {{}, RoutineStatus::kRunning};
}

RoutineStep BoundForward::StepRecover(const DriveContext& ctx) {
  const RoutineStep step = back_off_.Step(ctx);
  if (step.status == RoutineStatus::kRunning) return step;
  if (++recoveries_ > kMaxRecoveries) {
    outcome_ = BoundOutcome::kProblem;
    return {{}, RoutineStatus::kFailed};
  }
  // Set up again from here: into the open, orient, scan. When the set-up itself was stuck
  // getting into the open (a corner, the beacon's wall: no way to the open clearance), the
  // back-off has done what that step is for, and the set-up goes on with orienting; trying
  // it again from the same place looped until the mission's limit (medium_2026_019, _161).
  const bool open_failed = stuck_in_ == BoundPhase::kIntoOpen;
  Enter(open_failed ? BoundPhase::kOrient : BoundPhase::kIntoOpen, ctx.world);
  return {{}, RoutineStatus::kRunning};
}

RoutineStep BoundForward::StepPhase(const DriveContext& ctx) {
  const WorldModel& world = ctx.world;
  switch (phase_) {
    case BoundPhase::kSearch: {
      const RoutineStep step = StepSearch(ctx);
      if (step.status == RoutineStatus::kFailed) outcome_ = BoundOutcome::kProblem;
      return step;
    }
    case BoundPhase::kIntoOpen: {
      const RoutineStep step = into_open_.Step(ctx);
      if (step.status != RoutineStatus::kRunning) Enter(BoundPhase::kOrient, world);
      return Watched(step, world);
    }
    case BoundPhase::kRecover:
      return StepRecover(ctx);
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
      return Watched(step, world);
    }
    case BoundPhase::kRotate: {
      const RoutineStep step = rotate_.Step(ctx);
      if (step.status != RoutineStatus::kRunning) outcome_ = BoundOutcome::kReachedCover;
      return step;
    }
    case BoundPhase::kToWaypoint: {
      const RoutineStep step = to_waypoint_.Step(ctx);
      if (step.status == RoutineStatus::kDone && world.endpoint_borrowed()) {
        // Arrived by a teammate's estimate without a sighting of its own: no END on that (its
        // range may be metres off: medium_31337_003 ended 4.95 m from the beacon). Look for
        // the beacon from here; an own sighting restarts the approach on the own estimate.
        confirming_ = true;
        Enter(BoundPhase::kSearch, world);
        return {{}, RoutineStatus::kRunning};
      }
      if (step.status == RoutineStatus::kDone) outcome_ = BoundOutcome::kReachedEndpoint;
      if (step.status == RoutineStatus::kFailed) outcome_ = BoundOutcome::kProblem;
      return Watched(step, world);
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
  const bool wall_camera =
      phase_ == BoundPhase::kScan || phase_ == BoundPhase::kToWall || phase_ == BoundPhase::kSearch;
  out.want_frames = {true, wall_camera};
  return out;
}

}  // namespace overwatch::behavior
