#include "overwatch/core/behavior/bounding_behavior.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

using protocol::MessageType;

constexpr int kStartSightings = 5;  // beacon sightings averaged for the START range
constexpr int kStartSweepsBeforeGivingUp = 2;
// A far beacon (8 px wide at 19 m) may be sighted only now and then: after this long in START
// with an estimate, its range is frozen with fewer than kStartSightings sightings.
constexpr double kStartFreezeAfterS = 20.0;
constexpr double kDangerTurnFactor = 1.3;

double Round(double value, double step) { return std::round(value / step) * step; }

int TurnOf(const protocol::ParsedMessage& parsed) {
  return parsed.argument ? static_cast<int>(std::lround(*parsed.argument)) : 0;
}

}  // namespace

BehaviorOptions BoundingBehavior::Validated(const BehaviorOptions& options) {
  options.Validate();
  return options;
}

BoundingBehavior::BoundingBehavior(const BehaviorOptions& options)
    : options_(Validated(options)),
      world_(options_),
      messenger_(options_.robot_name, options_.teammates, options_.messages),
      coordinator_(options_.robot_name, options_.teammates, options_.start_tie_tolerance_m),
      search_(options_.robot.camera),
      team_cover_(options_),
      bound_(options_, &team_cover_),
      eyes_(options_.robot.camera) {}

bool BoundingBehavior::danger_active() const {
  return danger_until_ns_ && world_.now_ns() < *danger_until_ns_;
}

Outputs BoundingBehavior::Step(const Inputs& inputs) {
  world_.Update(inputs);
  team_cover_.Receive(inputs.cover_inbox);
  HandleMessages(inputs);
  SyncRole();
  Outputs out;
  switch (state_) {
    case State::kStart:
      StepStart(out);
      break;
    case State::kBoundForward:
      StepBound(out);
      break;
    case State::kWatch:
      StepWatch(out);
      break;
    case State::kEnd:
      StepEnd(out);
      break;
  }
  out.cmd_vel = SafeCommand(Drive(), out.cmd_vel);
  Announce();
  messenger_.Flush(world_.now_ns(), out.outbox);
  out.cover_outbox = team_cover_.TakeOutbox();
  out.cover_choice = bound_.TakeCoverChoice();
  out.state = state_;
  out.bound_phase = state_ == State::kBoundForward ? bound_.phase() : BoundPhase::kFinished;
  out.state_changed = state_ != reported_state_;
  reported_state_ = state_;
  return out;
}

void BoundingBehavior::HandleMessages(const Inputs& inputs) {
  for (const std::string& name : inputs.lost_teammates) {
    coordinator_.OnTeammateLost(name, world_.now_ns());
    world_.ForgetTeammate(name);
  }
  coordinator_.SetOwnRange(world_.EndpointRange());
  for (const Incoming& message : messenger_.Receive(inputs.inbox)) OnMessage(message);
}

void BoundingBehavior::OnMessage(const Incoming& message) {
  const protocol::ParsedMessage& parsed = message.parsed;
  const std::string& from = message.sender;
  switch (parsed.type) {
    case MessageType::kReady:
      coordinator_.OnReady(from, parsed.argument);
      if (parsed.argument) world_.SetTeammateRange(from, *parsed.argument);
      break;
    case MessageType::kBearing:
      if (parsed.argument) world_.SetTeammateBearing(from, vision::DegToRad(*parsed.argument));
      break;
    case MessageType::kWatching:
      coordinator_.OnWatching(from, TurnOf(parsed), parsed.next, message.stamp_ns);
      break;
    case MessageType::kMoving:
      coordinator_.OnMoving(from, TurnOf(parsed));
      break;
    case MessageType::kStopped:
      coordinator_.OnStopped(from, parsed.next ? std::optional<int>(TurnOf(parsed)) : std::nullopt,
                             parsed.next);
      break;
    case MessageType::kEndpoint:
      if (parsed.point) world_.OfferTeammateEndpoint({parsed.point->x_m, parsed.point->y_m});
      break;
    case MessageType::kDanger:
      danger_until_ns_ = world_.now_ns() + static_cast<std::int64_t>(options_.danger_hold_s * 1e9);
      bound_.Hurry();
      break;
    case MessageType::kUnknown:
      break;
  }
}

void BoundingBehavior::SyncRole() {
  switch (coordinator_.role()) {
    case Role::kUndecided:
      state_ = State::kStart;
      break;
    case Role::kMover:
      if (state_ != State::kBoundForward || bound_turn_ != coordinator_.turn()) StartBound(false);
      break;
    case Role::kSolo:
      if (state_ != State::kBoundForward) StartBound(true);
      break;
    case Role::kWatcher:
      if (state_ != State::kWatch) eyes_.Reset();
      state_ = State::kWatch;
      break;
    case Role::kDone:
      state_ = State::kEnd;
      break;
  }
}

void BoundingBehavior::StartBound(bool solo) {
  state_ = State::kBoundForward;
  stage_ = Stage::kBounding;
  bound_turn_ = coordinator_.turn();
  bound_reached_endpoint_ = false;
  still_since_ns_.reset();
  BoundRequest request;
  request.solo = solo;
  request.fallback_side = options_.robot_name < options_.teammates.front() ? WayPointSide::kLeft
                                                                           : WayPointSide::kRight;
  request.team_size = options_.teammates.size() + 1;
  bound_.Start(request, world_);
}

DriveContext BoundingBehavior::Drive() const {
  const bool danger = danger_active();
  return DriveContext{world_, options_,
                      danger ? options_.danger_speed_mps : options_.normal_speed_mps,
                      options_.max_turn_rate_radps * (danger ? kDangerTurnFactor : 1.0)};
}

void BoundingBehavior::EyesOnWaypoint(Outputs& out) const {
  for (int camera = 0; camera < robot::kNumCameras; ++camera) {
    out.pan_cmd_rad[static_cast<std::size_t>(camera)] =
        KeepEyesOnWaypoint(world_, camera, options_.robot.camera).value_or(0.0);
  }
}

void BoundingBehavior::StepStart(Outputs& out) {
  out.want_frames = {true, true};
  if (!start_ns_) start_ns_ = world_.now_ns();
  if (!world_.endpoint()) {
    out.pan_cmd_rad = search_.Step(world_);
    if (search_.completed_sweeps() >= kStartSweepsBeforeGivingUp) {
      coordinator_.SetOwnStartRange(std::nullopt);
    }
    return;
  }
  EyesOnWaypoint(out);
  const std::optional<double> range = world_.EndpointRange();
  const bool waited = ElapsedS(*start_ns_, world_.now_ns()) >= kStartFreezeAfterS;
  if (range && (world_.endpoint_sightings() >= kStartSightings || waited)) {
    coordinator_.SetOwnStartRange(Round(*range, 0.01));
  }
}

void BoundingBehavior::StepBound(Outputs& out) {
  if (stage_ == Stage::kBounding) {
    const BoundStep step = bound_.Step(Drive());
    out.cmd_vel = step.cmd;
    out.pan_cmd_rad = step.pan_rad;
    out.want_frames = step.want_frames;
    if (step.outcome == BoundOutcome::kRunning) return;
    bound_reached_endpoint_ = step.outcome == BoundOutcome::kReachedEndpoint;
    stage_ = Stage::kSettling;
    still_since_ns_.reset();
  }
  Settle(out);
}

void BoundingBehavior::Settle(Outputs& out) {
  out.cmd_vel = {};
  out.want_frames = {true, false};
  EyesOnWaypoint(out);
  if (!IsStill(world_)) {
    still_since_ns_.reset();
    return;
  }
  if (!still_since_ns_) still_since_ns_ = world_.now_ns();
  if (ElapsedS(*still_since_ns_, world_.now_ns()) < options_.stopped_hold_s) return;
  if (bound_reached_endpoint_) {
    coordinator_.FinishMission();
  } else {
    coordinator_.FinishBound();
  }
  const bool solo_again = coordinator_.role() == Role::kSolo;
  SyncRole();
  if (solo_again) StartBound(true);
}

void BoundingBehavior::StepWatch(Outputs& out) {
  team_cover_.Watch(world_, options_.robot.camera);
  const WatchOutput watch = eyes_.Step(world_);
  out.pan_cmd_rad = watch.pan_rad;
  out.want_frames = watch.want_frames;
  if (!world_.endpoint() && !watch.want_frames[1]) {  // never saw the beacon: camera 1 sweeps
    out.pan_cmd_rad[1] = search_.Step(world_, {false, true})[1];
    out.want_frames[1] = true;
  }
  if (watch.danger_bearing_rad) {
    const double degrees = Round(vision::RadToDeg(*watch.danger_bearing_rad), 0.1);
    messenger_.SendOnce(protocol::FormatMessage(MessageType::kDanger, degrees));
  }
}

void BoundingBehavior::StepEnd(Outputs& out) {
  EyesOnWaypoint(out);
  out.want_frames = {false, false};
}

void BoundingBehavior::Announce() {
  if (const std::optional<std::string> text = coordinator_.StandingText()) {
    messenger_.SetStanding(Channel::kState, {*text});
  }
  std::vector<std::string> position;
  const std::optional<double> bearing = GetWayPointBearing(world_);
  const std::optional<double> range = world_.EndpointRange();
  if (coordinator_.team_past_start() && bearing && range) {
    const double degrees = Round(vision::RadToDeg(*bearing), 0.1);
    position = {protocol::FormatMessage(MessageType::kBearing, degrees),
                protocol::FormatMessage(MessageType::kReady, Round(*range, 0.01))};
  }
  // A teammate that never found the beacon gets this robot's own estimate (not a borrowed one:
  // an estimate passed on would outlive the sightings it came from).
  if (coordinator_.AnyMateWithoutRange() && world_.endpoint() && !world_.endpoint_borrowed()) {
    const Eigen::Vector2d e = *world_.endpoint();
    position.push_back(protocol::FormatEndpoint(Round(e.x(), 0.01), Round(e.y(), 0.01)));
  }
  if (!position.empty() || position_announced_) {
    messenger_.SetStanding(Channel::kPosition, position);
    position_announced_ = !position.empty();
  }
}

}  // namespace overwatch::behavior
