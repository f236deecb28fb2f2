#pragma once
// One robot's hardware as the bridge sees it: the seed's seven robot servers (StartServers,
// ARL-MR-589 3.5.1: drive command, odometry, sonar, two cameras, pan-tilt, compass) plus the
// planned single-line LADAR. The bridge puts each on the robot's DDS topics; the behavior and
// the topics never see which implementation is behind it.
//
// Implementations: SimBackend (the shared simulated world, over the world IPC). A hardware
// backend implements this interface and adds one BackendKind; nothing else changes.
//
// Units and frames: metres, radians, body frame x forward / y left; pan + = left; stamps in
// nanoseconds on the backend's clock (sim time for the simulator, the system clock on a robot).
// Threading: not thread-safe; the bridge calls it from one thread.
// Failures: a device that cannot be reached at construction or is lost later throws
// BackendError; the bridge treats that as fatal.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/geometry/pose.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::nodes {

class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A reading and the backend time it was taken at.
template <typename T>
struct Stamped {
  T value{};
  std::int64_t stamp_ns = 0;
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;

  virtual const std::string& robot() const = 0;

  // DriveCommand server: body-frame velocity, held by the base until the next command.
  virtual void SetCommand(const Twist2D& cmd) = 0;
  void Stop() { SetCommand(Twist2D{}); }

  // Pan-tilt server: absolute pan target of camera 0 (left) or 1 (right); the unit slews to it.
  virtual void SetPan(int camera, double pan_rad) = 0;
  virtual Stamped<double> ReadPan(int camera) = 0;

  virtual Stamped<sonar::SonarRing> ReadSonar() = 0;  // metres by sonar index
  virtual Stamped<double> ReadCompass() = 0;          // world yaw, radians CCW from east
  virtual Stamped<Odometry2D> ReadOdometry() = 0;     // integrated pose (drifts) + velocity
  // Camera servers: one RGB frame (CV_8UC3) from camera 0 or 1, its stamp and pan inside.
  virtual behavior::CameraFrame GrabFrame(int camera) = 0;
  // nullopt when this robot has no LADAR fitted.
  virtual std::optional<Stamped<behavior::LadarScan>> ReadLadar() = 0;
};

}  // namespace overwatch::nodes
