#pragma once
// The simulator's robot::Robot: one robot of the shared sim::World, in process. The in-process
// runner samples every robot through one of these, and the world server serves each bridge's
// IPC requests onto one, so both deployments exercise the same path into the World.
//
// Stamps are the World's sim time. Commands are clamped by the World (base limits, pan
// limits); camera indices outside [0, kNumCameras) throw std::out_of_range (a programming error
// of the caller). Beyond the interface it offers what only a simulator knows (ground truth).
#include <optional>
#include <string>

#include "overwatch/robot/robot.hpp"
#include "overwatch/sim/world.hpp"

namespace overwatch::sim {

class SimulatedRobot final : public robot::Robot {
 public:
  // world is borrowed and must outlive this. Throws std::out_of_range for a name the world has
  // no robot by.
  SimulatedRobot(World& world, std::string name);

  const std::string& name() const override { return name_; }
  void SetCommand(const Twist2D& cmd) override;
  void SetPan(int camera, double pan_rad) override;
  robot::Stamped<double> ReadPan(int camera) override;
  robot::Stamped<robot::SonarRing> ReadSonar() override;
  robot::Stamped<double> ReadCompass() override;
  robot::Stamped<Odometry2D> ReadOdometry() override;
  robot::CameraFrame GrabFrame(int camera) override;
  std::optional<robot::Stamped<robot::LadarScan>> ReadLadar() override;

  // Ground truth of this robot, and the world's time (what every stamp above is).
  GroundTruth Truth() const;
  std::int64_t now_ns() const;

 private:
  template <typename T>
  robot::Stamped<T> Now(T value) const {
    return {std::move(value), world_->time_ns()};
  }

  World* world_;
  std::string name_;
};

}  // namespace overwatch::sim
