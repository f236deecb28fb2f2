#include "overwatch/sim/simulated_robot.hpp"

#include <stdexcept>
#include <utility>

namespace overwatch::sim {

SimulatedRobot::SimulatedRobot(World& world, std::string name)
    : world_(&world), name_(std::move(name)) {
  world_->Truth(name_);  // throws std::out_of_range for an unknown robot
}

void SimulatedRobot::SetCommand(const Twist2D& cmd) { world_->SetCommand(name_, cmd); }

void SimulatedRobot::SetPan(int camera, double pan_rad) { world_->SetPan(name_, camera, pan_rad); }

robot::Stamped<double> SimulatedRobot::ReadPan(int camera) {
  return Now(world_->Pan(name_, camera));
}

robot::Stamped<robot::SonarRing> SimulatedRobot::ReadSonar() { return Now(world_->Sonar(name_)); }

robot::Stamped<double> SimulatedRobot::ReadCompass() { return Now(world_->Compass(name_)); }

robot::Stamped<Odometry2D> SimulatedRobot::ReadOdometry() {
  return Now(world_->Odometry(name_));
}

robot::CameraFrame SimulatedRobot::GrabFrame(int camera) {
  return world_->RenderCamera(name_, camera);
}

std::optional<robot::Stamped<robot::LadarScan>> SimulatedRobot::ReadLadar() {
  if (!world_->robot_config(name_).ladar.fitted) return std::nullopt;
  return Now(world_->Ladar(name_));
}

GroundTruth SimulatedRobot::Truth() const { return world_->Truth(name_); }

std::int64_t SimulatedRobot::now_ns() const { return world_->time_ns(); }

}  // namespace overwatch::sim
