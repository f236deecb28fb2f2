#pragma once
// overwatch_behavior's node: a BehaviorDriver fed from DDS (docs/topics.md).
//
//   subscribes  rt/clock; rt/<r>/sonar, compass, odom (sensor_data), and scan only with
//               use_ladar (without it the driver drops scans anyway);
//               rt/<r>/camera/{left,right}/image_raw (images) + .../pan_tilt/state;
//               rt/<teammate>/message for every teammate (messages, requesting the
//               liveliness lease; one reader per teammate, each judged on its own)
//   publishes   rt/<r>/cmd_vel and rt/<r>/camera/{left,right}/pan_tilt/cmd (commands; a pan
//               target equal to the last one published is repeated only every
//               pan_refresh of wall time: a position target needs no stream),
//               rt/<r>/message (messages, offering the same liveliness lease)
//   with share_cover (BehaviorNodeOptions): rt/map/cover both ways and rt/map/cover_segments
//               (CoverLink); without it neither topic is touched, and the behavior's
//               cover outbox must stay empty (a non-empty one is counted, not sent)
// Commands are published at every behavior tick and repeated at least every
// heartbeat period of wall time, so that the bridge's command deadline only fires when this
// node is gone or stuck; repeated only while the clock is live: with no clock sample for
// clock_stale, a stop is repeated instead; and after the node itself did not run for longer than
// the liveliness lease (frozen, starved), it skips its ticks and repeats a stop (CommandHeartbeat)
// until it has fresh evidence about every teammate or, after resume_deadline_leases leases, it
// presumes those without lost (ResumeGuard, which owns the hold, with settle = half a lease). A
// frame's pan angle is the pan-tilt state with the frame's stamp.
// Contract for outside writers on a robot's line (tools, injectors): they must offer an
// automatic liveliness lease of at most liveliness_lease, or they do not match (incompatible
// QoS, liveliness). Requesting no lease instead is no way out: neither Fast DDS nor Cyclone
// then reports the writers' liveliness, and a teammate's loss would go unseen (measured).
// A matched outside writer that stays alive masks that teammate's loss until it leaves.
// Cameras: the node has a reader on a camera's image_raw only while the behavior wants that
// camera's frames (Outputs::want_frames of its last tick; both before the first), and the
// bridge grabs a camera only while it has a reader (BridgeNode): the in-process runner's
// "render only the cameras asked for", said over DDS in the way ROS 2 tools understand.
// Waiting: the node sleeps on a wait set that the clock reader notifies, until a clock sample
// arrives, the command heartbeat is due, a caller's descriptor is readable or max_wait passes.
#include <array>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/behavior/behavior_driver.hpp"
#include "overwatch/nodes/behavior/cover_link.hpp"
#include "overwatch/nodes/behavior/command_heartbeat.hpp"
#include "overwatch/nodes/behavior/resume_guard.hpp"
#include "overwatch/nodes/report/behavior_log.hpp"
#include "overwatch/nodes/util/wake_set.hpp"

namespace overwatch::nodes {

struct BehaviorDdsOptions {
  std::chrono::milliseconds liveliness_lease{1000};  // a teammate considered gone after this
  std::chrono::milliseconds heartbeat{100};          // command re-publish period, wall time
  std::chrono::milliseconds pan_refresh{1000};       // an unchanged pan target's period, wall
  std::chrono::milliseconds clock_stale{500};        // no clock sample this long: repeat a stop
  std::chrono::seconds clock_timeout{10};            // no clock sample this long (after the
                                                     // first) ends
  std::chrono::seconds start_timeout{120};           // no clock at all this long ends
  int resume_deadline_leases = 3;  // the longest hold after a freeze, in leases; >= 1
};

class BehaviorNode {
 public:
  // All borrowed; they must outlive the node. log may be null.
  BehaviorNode(const dds::Participant& participant, BehaviorDriver& driver,
               report::BehaviorLogWriter* log, const BehaviorDdsOptions& options = {});

  // One iteration: waits for the clock (at most max_wait, and not past the heartbeat's due
  // time; not at all once `fd`, if >= 0, is readable), feeds what arrived, steps the driver,
  // publishes. Returns the end reason once the node must end (the robot is already stopped).
  std::optional<report::EndReason> Spin(std::chrono::milliseconds max_wait, int fd = -1);
  // How many times a camera's image reader was made (the first included), per camera.
  int camera_readers_made(int camera) const { return cameras_.at(camera).readers_made; }
  // Publishes a zero drive command (used on shutdown too).
  void StopRobot();
  double now_s() const { return now_ns_ ? static_cast<double>(*now_ns_) * 1e-9 : 0.0; }
  // Set with share_cover only.
  const CoverLink* cover_link() const { return cover_ ? &*cover_ : nullptr; }
  // Sightings the behavior put in its outbox with sharing off (contract: none).
  std::uint64_t cover_unshared() const { return cover_unshared_; }
  // "cover sharing off" or "cover: sent N, received M, dropped K (...)", for the end line.
  std::string CoverSummary() const;

 private:
  struct Teammate {
    std::string name;
    std::unique_ptr<dds::Reader<msgs::RobotMessage>> line;
  };
  struct Camera {
    std::unique_ptr<dds::Reader<msgs::Image>> image;
    std::unique_ptr<dds::Reader<msgs::PanTiltState>> state;
    std::unique_ptr<dds::Writer<msgs::PanTiltCommand>> command;
    std::deque<std::pair<std::int64_t, double>> pans;  // (stamp, pan), newest last
    int readers_made = 0;
    std::optional<double> pan_published;  // the last pan target published, and when (wall)
    std::int64_t pan_published_ns = 0;
  };
  bool UpdateClock(std::chrono::milliseconds max_wait, int fd);  // true when time advanced
  void WantFrames(const std::array<bool, robot::kNumCameras>& want);  // image readers to match
  void TakeSensors();
  void TakeFrames(int camera);
  void TakeMessages();
  void TakeCover();
  void Publish(const behavior::Outputs& out);
  void PublishCommands(const behavior::Outputs& out);
  void Heartbeat();
  void CheckRunning();  // detects that this node was not running (CommandHeartbeat::OnLoop)
  void CheckResume();   // ends a hold on fresh evidence or at its deadline (ResumeGuard)
  std::optional<report::EndReason> ClockLost() const;

  WakeSet wake_;  // first: the clock reader's callback notifies it
  const dds::Participant& participant_;
  BehaviorDriver& driver_;
  report::BehaviorLogWriter* log_;
  BehaviorDdsOptions options_;
  std::string robot_;
  dds::Reader<msgs::Clock> clock_;
  dds::Reader<msgs::SonarRing> sonar_;
  dds::Reader<msgs::CompassHeading> compass_;
  dds::Reader<msgs::Odometry> odometry_;
  std::unique_ptr<dds::Reader<msgs::LaserScan>> scan_;  // with use_ladar only
  std::vector<Teammate> teammates_;
  dds::Writer<msgs::Twist> cmd_vel_;
  dds::Writer<msgs::RobotMessage> message_;
  std::array<Camera, robot::kNumCameras> cameras_;
  std::optional<CoverLink> cover_;
  std::map<std::string, std::uint64_t> cover_dropped_seen_;  // counts already warned about
  std::uint64_t cover_unshared_ = 0;
  std::optional<std::int64_t> now_ns_;
  behavior::State state_ = behavior::State::kStart;
  std::chrono::steady_clock::time_point started_, last_clock_;
  ResumeGuard resume_;         // owns the freeze hold; before heartbeat_, which asks it
  CommandHeartbeat heartbeat_;
  bool holding_ = false;  // the clock is stale and a stop is being repeated
};

}  // namespace overwatch::nodes
