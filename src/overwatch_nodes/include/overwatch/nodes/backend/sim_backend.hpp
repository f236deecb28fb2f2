#pragma once
// RobotBackend over the shared simulated world: every call is one world IPC request on this
// robot's socket. Stamps are sim time. Owns its connection; closing it (destruction, or the
// process dying) makes the world stop this robot.
#include <string>

#include "overwatch/nodes/backend/robot_backend.hpp"
#include "overwatch/nodes/world/world_client.hpp"

namespace overwatch::nodes {

class SimBackend : public RobotBackend {
 public:
  // Throws BackendError when the socket is unreachable or serves another robot than `robot`.
  SimBackend(const std::string& robot, const std::string& socket_path);

  const std::string& robot() const override { return client_.robot(); }
  void SetCommand(const Twist2D& cmd) override { client_.SetCommand(cmd); }
  void SetPan(int camera, double pan_rad) override { client_.SetPan(camera, pan_rad); }
  Stamped<double> ReadPan(int camera) override { return client_.Pan(camera); }
  Stamped<sonar::SonarRing> ReadSonar() override { return client_.Sonar(); }
  Stamped<double> ReadCompass() override { return client_.Compass(); }
  Stamped<Odometry2D> ReadOdometry() override { return client_.Odometry(); }
  behavior::CameraFrame GrabFrame(int camera) override { return client_.Camera(camera); }
  std::optional<Stamped<behavior::LadarScan>> ReadLadar() override;

 private:
  world::WorldClient client_;
};

}  // namespace overwatch::nodes
