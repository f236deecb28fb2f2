#pragma once
// What a behavior needs of a robot: its sensors in, its commands out. The seed's seven robot
// servers (StartServers, ARL-MR-589 3.5.1: drive command, odometry, sonar, two cameras,
// pan-tilt, compass) plus the planned single-line LADAR. An interface package in the
// nav2_core sense: no implementation of any hardware lives here.
//
// Implementations: sim::SimulatedRobot (one robot of the shared sim::World, in process: the
// in-process runner and the world server use it), nodes::WorldRobot (that same simulated robot
// reached over the world IPC, as the bridge sees it); a hardware driver is one more.
//
// Units and frames: metres, radians, body frame x forward / y left; pan + = left; stamps in
// nanoseconds on the robot's clock (sim time for the simulator, the robot's own clock on
// hardware). Commands are held by the robot until replaced.
// Threading: not thread-safe; one caller thread.
// Failures: a robot that cannot be reached at construction or is lost later throws
// RobotError; callers treat that as fatal for the robot.
#include <optional>
#include <stdexcept>
#include <string>

#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/sensors.hpp"

namespace overwatch::robot {

class RobotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Robot {
 public:
  virtual ~Robot() = default;

  virtual const std::string& name() const = 0;

  // DriveCommand server: body-frame velocity, held by the base until the next command (the
  // base clamps it to its limits).
  virtual void SetCommand(const Twist2D& cmd) = 0;
  void Stop() { SetCommand(Twist2D{}); }

  // Pan-tilt server: absolute pan target of camera 0 (left) or 1 (right); the unit slews to it.
  virtual void SetPan(int camera, double pan_rad) = 0;
  virtual Stamped<double> ReadPan(int camera) = 0;

  virtual Stamped<SonarRing> ReadSonar() = 0;       // metres by sonar index
  virtual Stamped<double> ReadCompass() = 0;        // world yaw, radians CCW from east
  virtual Stamped<Odometry2D> ReadOdometry() = 0;   // integrated pose (drifts) + velocity
  // Camera servers: one RGB frame (CV_8UC3) from camera 0 or 1, its stamp and pan inside; a
  // fresh buffer every call (callers may keep it).
  virtual CameraFrame GrabFrame(int camera) = 0;
  // nullopt when this robot has no LADAR fitted.
  virtual std::optional<Stamped<LadarScan>> ReadLadar() = 0;
};

}  // namespace overwatch::robot
