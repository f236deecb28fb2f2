#pragma once
// One skid-steer base: unicycle kinematics with speed and acceleration limits, motion stopped at
// contact (never through a wall), contact events counted, and a drifting wheel odometry.
// World frame, metres, radians, seconds.
#include <random>

#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/sim_options.hpp"
#include "scene.hpp"

namespace overwatch::sim {

class RobotBase {
 public:
  // `index` is this robot's cylinder robot-index in the Scene; `base` its robot config's base;
  // contact_margin_m as PhysicsOptions. `rng` seeds the odometry errors.
  RobotBase(int index, const Pose2D& start, const robot::BaseConfig& base, double contact_margin_m,
            const OdometryOptions& odo, std::uint64_t rng_seed);

  // Clamps to |v| <= max_speed, |w| <= max_yaw_rate; held until the next call.
  void SetCommand(const Twist2D& cmd);
  // Advances by dt_s (<= max_substep_s) against the scene's walls and other robots.
  void SubStep(double dt_s, const Scene& scene);

  const Pose2D& pose() const { return pose_; }
  const Twist2D& velocity() const { return velocity_; }
  const Twist2D& command() const { return command_; }
  const Odometry2D& odometry() const { return odometry_; }
  double distance_m() const { return distance_m_; }
  int collisions() const { return collisions_; }
  bool in_contact() const { return in_contact_; }

 private:
  void Accelerate(double dt_s);
  Pose2D Advance(double fraction, double dt_s) const;
  // Largest fraction of the sub-step's translation that keeps the clearance >= radius.
  double FreeFraction(double dt_s, const Scene& scene) const;
  void UpdateContact(bool blocked, const Scene& scene);
  void UpdateOdometry(double dt_s);

  int index_;
  robot::BaseConfig base_;
  double contact_margin_m_;
  OdometryOptions odo_;
  Pose2D pose_;
  Twist2D velocity_;
  Twist2D command_;
  Odometry2D odometry_;
  double distance_m_ = 0;
  int collisions_ = 0;
  bool in_contact_ = false;
  double left_scale_ = 1;
  double right_scale_ = 1;
  std::mt19937_64 rng_;
};

}  // namespace overwatch::sim
