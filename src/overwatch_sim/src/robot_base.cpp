#include "robot_base.hpp"

#include <algorithm>
#include <cmath>

#include "geometry2d.hpp"
#include "rng.hpp"

namespace overwatch::sim {
namespace {

constexpr double kTouchM = 1e-4;     // clearance below radius + this counts as touching
constexpr int kBisections = 20;      // FreeFraction resolution: 2^-20 of a sub-step

double StepToward(double current, double target, double max_delta) {
  return current + std::clamp(target - current, -max_delta, max_delta);
}

}  // namespace

RobotBase::RobotBase(int index, const Pose2D& start, const robot::BaseConfig& base,
                     double contact_margin_m, const OdometryOptions& odo, std::uint64_t rng_seed)
    : index_(index),
      base_(base),
      contact_margin_m_(contact_margin_m),
      odo_(odo),
      pose_(start),
      rng_(rng_seed) {
  odometry_.pose = start;
  left_scale_ = 1.0 + Gauss(rng_, odo_.wheel_scale_sigma);
  right_scale_ = 1.0 + Gauss(rng_, odo_.wheel_scale_sigma);
}

void RobotBase::SetCommand(const Twist2D& cmd) {
  const double v = std::isfinite(cmd.linear_mps) ? cmd.linear_mps : 0.0;
  const double w = std::isfinite(cmd.angular_radps) ? cmd.angular_radps : 0.0;
  command_.linear_mps = std::clamp(v, -base_.max_speed_mps, base_.max_speed_mps);
  command_.angular_radps = std::clamp(w, -base_.max_yaw_rate_radps, base_.max_yaw_rate_radps);
}

void RobotBase::Accelerate(double dt_s) {
  velocity_.linear_mps = StepToward(velocity_.linear_mps, command_.linear_mps,
                                    base_.max_linear_accel_mps2 * dt_s);
  velocity_.angular_radps = StepToward(velocity_.angular_radps, command_.angular_radps,
                                       base_.max_angular_accel_radps2 * dt_s);
}

// Midpoint integration of the unicycle; `fraction` scales the translation only.
Pose2D RobotBase::Advance(double fraction, double dt_s) const {
  const double yaw_mid = pose_.yaw_rad + 0.5 * velocity_.angular_radps * dt_s;
  const double ds = fraction * velocity_.linear_mps * dt_s;
  return {pose_.x_m + ds * std::cos(yaw_mid), pose_.y_m + ds * std::sin(yaw_mid),
          geo::WrapAngle(pose_.yaw_rad + velocity_.angular_radps * dt_s)};
}

double RobotBase::FreeFraction(double dt_s, const Scene& scene) const {
  const double now = scene.Clearance(pose_.position(), index_);
  const double full = scene.Clearance(Advance(1.0, dt_s).position(), index_);
  if (full >= base_.radius_m || full >= now) return 1.0;  // free, or moving away from contact
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double c = scene.Clearance(Advance(mid, dt_s).position(), index_);
    (c >= base_.radius_m ? lo : hi) = mid;
  }
  return lo;
}

void RobotBase::SubStep(double dt_s, const Scene& scene) {
  Accelerate(dt_s);
  const double fraction = FreeFraction(dt_s, scene);
  const Pose2D next = Advance(fraction, dt_s);
  distance_m_ += (next.position() - pose_.position()).norm();
  pose_ = next;
  const bool blocked = fraction < 1.0;
  if (blocked) velocity_.linear_mps = 0.0;
  UpdateContact(blocked, scene);
  UpdateOdometry(dt_s);
}

// One event per contact: it starts when the motion is blocked or the clearance falls to the
// radius, and ends only once the clearance exceeds radius + contact_margin_m.
void RobotBase::UpdateContact(bool blocked, const Scene& scene) {
  const double clearance = scene.Clearance(pose_.position(), index_);
  if (!in_contact_ && (blocked || clearance < base_.radius_m + kTouchM)) {
    in_contact_ = true;
    ++collisions_;
  } else if (in_contact_ && clearance > base_.radius_m + contact_margin_m_) {
    in_contact_ = false;
  }
}

// Wheel speeds from the true body velocity, each with a per-run scale error and noise that
// grows with the wheel's speed (a stopped wheel reads exactly zero).
void RobotBase::UpdateOdometry(double dt_s) {
  const double half_track = 0.5 * base_.width_m;
  const double true_left = velocity_.linear_mps - velocity_.angular_radps * half_track;
  const double true_right = velocity_.linear_mps + velocity_.angular_radps * half_track;
  const double sigma = odo_.wheel_noise_sigma_mps;
  const double left = true_left * left_scale_ +
                      Gauss(rng_, sigma) * std::min(1.0, std::abs(true_left) / base_.max_speed_mps);
  const double right = true_right * right_scale_ +
                       Gauss(rng_, sigma) * std::min(1.0, std::abs(true_right) / base_.max_speed_mps);
  odometry_.velocity = {0.5 * (left + right), (right - left) / base_.width_m};
  Pose2D& p = odometry_.pose;
  const double yaw_mid = p.yaw_rad + 0.5 * odometry_.velocity.angular_radps * dt_s;
  p.x_m += odometry_.velocity.linear_mps * dt_s * std::cos(yaw_mid);
  p.y_m += odometry_.velocity.linear_mps * dt_s * std::sin(yaw_mid);
  p.yaw_rad = geo::WrapAngle(p.yaw_rad + odometry_.velocity.angular_radps * dt_s);
}

}  // namespace overwatch::sim
