// STAND-IN: see standin_behavior.hpp.
#include "standin_behavior.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::mission::standin {
namespace {

using behavior::State;
constexpr double kBoundM = 2.5;
constexpr double kSpeedMps = 0.3;
constexpr double kPi = 3.14159265358979323846;

double Wrap(double a) { return std::remainder(a, 2 * kPi); }

}  // namespace

LeapfrogBehavior::LeapfrogBehavior(const RobotSetup& setup)
    : name_(setup.name), companion_(setup.companions.empty() ? "" : setup.companions.front()) {
  const sim::Arena& arena = *setup.arena;
  const auto& e = arena.endpoint;
  beacon_ = e.at;
  const Eigen::Vector2d out(std::cos(e.facing_rad), std::sin(e.facing_rad));
  const Eigen::Vector2d along(-out.y(), out.x());
  const double side = name_ < companion_ ? 0.6 : -0.6;
  final_stop_ = beacon_ + out * 1.0 + along * side;
  double own = 0;
  double other = 0;
  for (const auto& r : arena.robots) {
    const double d = (r.pose.position() - beacon_).norm();
    if (r.name == name_) {
      pose_ = r.pose;
      own = d;
    } else if (r.name == companion_) {
      other = d;
    }
  }
  first_ = own > other + 0.05 || (std::abs(own - other) <= 0.05 && name_ < companion_);
  bound_start_ = pose_.position();
}

void LeapfrogBehavior::Estimate(const behavior::Inputs& in) {
  if (in.compass_yaw_rad) pose_.yaw_rad = *in.compass_yaw_rad;
  if (in.odometry) speed_mps_ = in.odometry->velocity.linear_mps;
  if (last_ns_) {
    const double dt = static_cast<double>(in.now_ns - *last_ns_) * 1e-9;
    pose_.x_m += speed_mps_ * dt * std::cos(pose_.yaw_rad);
    pose_.y_m += speed_mps_ * dt * std::sin(pose_.yaw_rad);
  }
  last_ns_ = in.now_ns;
}

void LeapfrogBehavior::StartBound(int turn) {
  turn_ = turn;
  state_ = State::kBoundForward;
  bound_start_ = pose_.position();
  arrived_ = false;
}

void LeapfrogBehavior::Handle(const behavior::Inputs& in) {
  for (const auto& m : in.inbox) {
    if (m.sender != companion_) continue;
    const auto parsed = protocol::ParseMessage(m.text);
    if (parsed.type == protocol::MessageType::kStopped) solo_ = true;
    const int turn = parsed.argument ? static_cast<int>(*parsed.argument) : -1;
    if (state_ == State::kWatch && parsed.type == protocol::MessageType::kWatching &&
        turn > handled_) {
      handled_ = turn;
      StartBound(turn + 1);
    }
  }
  if (state_ == State::kWatch && solo_) StartBound(turn_ + 1);
}

Twist2D LeapfrogBehavior::Drive(const behavior::Inputs& in) {
  const Eigen::Vector2d here = pose_.position();
  const bool final_leg = solo_ || (final_stop_ - here).norm() < kBoundM + 0.5;
  const Eigen::Vector2d to_stop = final_stop_ - bound_start_;
  const Eigen::Vector2d target =
      final_leg ? final_stop_ : bound_start_ + to_stop.normalized() * kBoundM;
  const double distance = (target - here).norm();
  bool blocked = false;
  if (in.sonar) blocked = sonar::GroupBySide(*in.sonar).front_m < 0.45;
  if (distance < 0.15 || blocked) arrived_ = true;
  if (arrived_) {
    if (std::abs(speed_mps_) < 0.005) state_ = final_leg ? State::kEnd : State::kWatch;
    return {};
  }
  const double error = Wrap(std::atan2(target.y() - here.y(), target.x() - here.x()) - pose_.yaw_rad);
  return Twist2D{std::abs(error) < 0.3 ? kSpeedMps : 0.0, std::clamp(1.5 * error, -0.8, 0.8)};
}

std::string LeapfrogBehavior::StandingText() const {
  switch (state_) {
    case State::kBoundForward: return "MOVING " + std::to_string(turn_);
    case State::kWatch: return "WATCHING " + std::to_string(turn_);
    case State::kEnd: return "STOPPED";
    case State::kStart: break;
  }
  return "READY";
}

void LeapfrogBehavior::Announce(std::int64_t now_ns, behavior::Outputs& out) {
  const std::string text = StandingText();
  if (text == announced_text_ && announced_ns_ && now_ns - *announced_ns_ < 1'000'000'000) return;
  out.outbox.push_back(protocol::MakeMessage(name_, text, now_ns, ++number_));
  announced_text_ = text;
  announced_ns_ = now_ns;
}

behavior::Outputs LeapfrogBehavior::Step(const behavior::Inputs& in) {
  const State before = state_;
  Estimate(in);
  if (state_ == State::kStart) {
    if (first_) StartBound(0);
    else state_ = State::kWatch;
  }
  Handle(in);
  behavior::Outputs out;
  if (state_ == State::kBoundForward) out.cmd_vel = Drive(in);
  out.want_frames = {false, false};
  out.state = state_;
  out.state_changed = state_ != before;
  Announce(in.now_ns, out);
  return out;
}

}  // namespace overwatch::mission::standin
