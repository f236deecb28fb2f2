#pragma once
// overwatch_bridge's node: one robot's robot::Robot on its DDS topics (docs/topics.md).
//
//   subscribes  rt/<r>/cmd_vel (commands), rt/<r>/camera/{left,right}/pan_tilt/cmd (commands),
//               rt/clock (clock; with ClockSource::kSim)
//   publishes   rt/<r>/sonar, rt/<r>/compass, rt/<r>/odom, rt/<r>/scan (sensor_data),
//               rt/<r>/camera/{left,right}/image_raw (images) and .../pan_tilt/state
//               (sensor_data, stamped like the frame it goes with), rt/map/position
//               (sensor_data: odometry and compass position reports for the map server)
// Sensors are sampled at their rates on the node's clock: sim time from rt/clock for the
// simulator, the monotonic wall clock for hardware.
// Cameras on demand: a camera's frame (and its pan-tilt state) is grabbed and published only
// while its image_raw writer has a matched reader, as ROS 2 camera drivers publish only to
// subscribers: the behavior node reads a camera only while its behavior wants that camera's
// frames (Outputs::want_frames), so a camera nobody reads is never rendered; any other reader
// (`ros2 topic echo`, a recorder) makes it publish.
// Waiting: the node sleeps on a wait set (WakeSet) that the clock and command readers notify,
// until one of them has data, the watchdog is due, or a caller's descriptor is readable.
// Safety: no drive command for command_deadline_s of wall time -> the base is stopped
// (CommandWatchdog), in the bridge's own code: the command readers request no deadline and no
// liveliness lease (QosProfile::CommandReader), so any commander drives the base, ROS 2's
// default writers (`ros2 topic pub`, teleop tools, Nav2) included, and the watchdog holds
// whatever QoS the commander offers.
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/util/periodic.hpp"
#include "overwatch/nodes/backend/packed_frames.hpp"
#include "overwatch/nodes/bridge/command_watchdog.hpp"
#include "overwatch/nodes/util/wake_set.hpp"
#include "overwatch/robot/robot.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace overwatch::nodes {

enum class ClockSource : std::uint8_t { kSim, kWall };
std::string_view to_string(ClockSource source);

struct BridgeOptions {
  ClockSource clock = ClockSource::kSim;
  // Rates in Hz of the node's clock, as overwatch mission's TickRates; 0 = not published.
  double sonar_hz = 10.0;       // [0, 1000]
  double odometry_hz = 20.0;    // odometry, compass and position reports; [0, 1000]
  double camera_hz = 10.0;      // both cameras and their pan-tilt states; [0, 1000]
  double ladar_hz = 5.0;        // for the map server; [0, 1000]
  double command_deadline_s = 0.5;  // (0, 10]
  // Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

class BridgeNode {
 public:
  // participant and backend are borrowed and must outlive the node. Throws dds errors when an
  // entity cannot be created, std::invalid_argument for invalid options.
  // config is the robot's calibration (what its sensor messages quote: the sonar cone and
  // echo interval).
  BridgeNode(const dds::Participant& participant, robot::Robot& backend,
             const robot::RobotConfig& config, const BridgeOptions& options);

  // One iteration: waits until a clock sample or a command arrives, the watchdog is due (or,
  // on the wall clock, a sensor), `fd` (if >= 0) is readable, or `max_wait` passes; then
  // applies new commands, runs the watchdog, publishes the sensors that are due. Returns true
  // when fd is readable (not read). Throws robot::RobotError when the robot is lost.
  bool Spin(std::chrono::milliseconds max_wait, int fd = -1);
  // Frames grabbed and published so far, per camera.
  std::uint64_t frames(int camera) const { return cameras_.at(camera).frames; }

  const CommandWatchdog& watchdog() const { return watchdog_; }
  std::optional<std::int64_t> now_ns() const { return now_ns_; }

 private:
  struct Camera {
    std::unique_ptr<dds::Reader<msgs::PanTiltCommand>> command;
    std::unique_ptr<dds::Writer<msgs::Image>> image;
    std::unique_ptr<dds::Writer<msgs::PanTiltState>> state;
    std::string frame_id;
    msgs::Image message;  // reused: its pixel buffer is allocated once
    std::optional<double> pan_sent;  // the last pan target sent to the backend
    std::uint64_t frames = 0;
  };
  bool Wait(std::chrono::milliseconds max_wait, int fd);
  // Nanoseconds of the steady clock since the node started (the kWall clock source's time).
  std::int64_t SinceStartNs() const;
  void UpdateClock();
  void ApplyCommands();
  void PublishDue();
  void PublishSonar();
  void PublishOdometry();
  void PublishCamera(int camera);
  void PublishLadar();

  WakeSet wake_;            // first: the readers' callbacks notify it
  robot::Robot& backend_;  // the robot the --backend factory built
  PackedFrameSource* packed_;  // the backend's packed frames, if it has them
  BridgeOptions options_;
  std::string robot_;       // its name
  robot::SonarLayout sonar_layout_;
  dds::Reader<msgs::Clock> clock_;
  dds::Reader<msgs::Twist> cmd_vel_;
  dds::Writer<msgs::SonarRing> sonar_;
  dds::Writer<msgs::CompassHeading> compass_;
  dds::Writer<msgs::Odometry> odometry_;
  dds::Writer<msgs::LaserScan> scan_;
  dds::Writer<msgs::PositionReport> position_;
  std::array<Camera, robot::kNumCameras> cameras_;
  CommandWatchdog watchdog_;
  std::optional<util::Periodic> sonar_tick_, odometry_tick_, camera_tick_, ladar_tick_;
  std::optional<std::int64_t> now_ns_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace overwatch::nodes
