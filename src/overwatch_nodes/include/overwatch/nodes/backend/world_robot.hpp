#pragma once
// A robot::Robot reached over the world IPC: one robot of the shared simulated world (served
// onto its sim::SimulatedRobot by the world process), as the bridge of the DDS deployment sees
// it. Every call is one request on this robot's socket; stamps are sim time. Owns its
// connection; closing it (destruction, or the process dying) makes the world stop this robot.
// Links no simulator: only the IPC.
#include <optional>
#include <string>

#include "overwatch/nodes/backend/packed_frames.hpp"
#include "overwatch/nodes/world/world_client.hpp"
#include "overwatch/robot/robot.hpp"

namespace overwatch::nodes {

class WorldRobot final : public robot::Robot, public PackedFrameSource {
 public:
  // Throws robot::RobotError when the socket is unreachable or serves another robot than `name`.
  WorldRobot(const std::string& name, const std::string& socket_path);

  const std::string& name() const override { return client_.robot(); }
  void SetCommand(const Twist2D& cmd) override { client_.SetCommand(cmd); }
  void SetPan(int camera, double pan_rad) override { client_.SetPan(camera, pan_rad); }
  robot::Stamped<double> ReadPan(int camera) override { return client_.Pan(camera); }
  robot::Stamped<robot::SonarRing> ReadSonar() override { return client_.Sonar(); }
  robot::Stamped<double> ReadCompass() override { return client_.Compass(); }
  robot::Stamped<Odometry2D> ReadOdometry() override { return client_.Odometry(); }
  robot::CameraFrame GrabFrame(int camera) override { return client_.Camera(camera); }
  std::optional<robot::Stamped<robot::LadarScan>> ReadLadar() override;
  // The frame as the world sent it: one copy out of the socket's buffer, none through cv::Mat.
  PackedFrameInfo GrabPackedFrame(int camera, std::vector<std::uint8_t>& rgb) override {
    return client_.PackedCamera(camera, rgb);
  }

 private:
  world::WorldClient client_;
};

}  // namespace overwatch::nodes
