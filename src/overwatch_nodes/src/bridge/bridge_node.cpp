#include "overwatch/nodes/bridge/bridge_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/nodes/util/wall_clock.hpp"

namespace overwatch::nodes {
namespace {

namespace topics = dds::topics;
using dds::QosProfile;

void RequireRate(const char* field, double hz) {
  if (!std::isfinite(hz) || hz < 0 || hz > 1000) {
    throw std::invalid_argument(std::string("bridge ") + field + " = " + std::to_string(hz) +
                                " out of range [0, 1000]");
  }
}

std::optional<util::Periodic> Every(double hz) {
  if (hz <= 0) return std::nullopt;
  return util::Periodic(hz);
}

// True (and marks it done) when the optional schedule has an occurrence due at now_ns.
bool Due(std::optional<util::Periodic>& tick, std::int64_t now_ns) {
  if (!tick || !tick->Due(now_ns)) return false;
  tick->Done(now_ns);
  return true;
}

topics::CameraSide Side(int camera) {
  return camera == 0 ? topics::CameraSide::kLeft : topics::CameraSide::kRight;
}

// The camera mount's state at stamp_ns (published beside each frame, or alone).
msgs::PanTiltState MountState(std::int64_t stamp_ns, double pan_rad, const std::string& frame_id) {
  msgs::PanTiltState state;
  state.header = dds::MakeHeader(stamp_ns, frame_id + "_mount");
  state.pan = pan_rad;
  return state;
}

dds::EventCallbacks Wakes(WakeSet& wake) {
  dds::EventCallbacks callbacks;
  callbacks.on_data = wake.Notifier();
  return callbacks;
}

const BridgeOptions& Validated(const BridgeOptions& options) {
  options.Validate();
  return options;
}

}  // namespace

std::string_view to_string(ClockSource source) {
  switch (source) {
    case ClockSource::kSim: return "sim";
    case ClockSource::kWall: return "wall";
  }
  return "?";
}

void BridgeOptions::Validate() const {
  RequireRate("sonar_hz", sonar_hz);
  RequireRate("odometry_hz", odometry_hz);
  RequireRate("camera_hz", camera_hz);
  RequireRate("ladar_hz", ladar_hz);
  if (!std::isfinite(command_deadline_s) || command_deadline_s <= 0 || command_deadline_s > 10) {
    throw std::invalid_argument("bridge command_deadline_s = " + std::to_string(command_deadline_s) +
                                " out of range (0, 10]");
  }
}

BridgeNode::BridgeNode(const dds::Participant& participant, robot::Robot& backend,
                       const robot::RobotConfig& config, const BridgeOptions& options)
    : backend_(backend),
      packed_(dynamic_cast<PackedFrameSource*>(&backend)),
      options_(Validated(options)),
      robot_(backend.name()),
      sonar_layout_(config.sonar),
      clock_(participant, std::string(topics::kClock), QosProfile::Clock(), Wakes(wake_)),
      // No deadline, no lease: any commander drives it, ROS 2 tools included; the watchdog
      // below stops the base when commands stop (QosProfile::CommandReader).
      cmd_vel_(participant, topics::CmdVel(robot_), QosProfile::CommandReader(), Wakes(wake_)),
      sonar_(participant, topics::Sonar(robot_), QosProfile::SensorData()),
      compass_(participant, topics::Compass(robot_), QosProfile::SensorData()),
      odometry_(participant, topics::Odometry(robot_), QosProfile::SensorData()),
      scan_(participant, topics::Scan(robot_), QosProfile::SensorData()),
      position_(participant, std::string(topics::kMapPositions), QosProfile::SensorData()),
      watchdog_(static_cast<std::int64_t>(options.command_deadline_s * 1e9)),
      sonar_tick_(Every(options.sonar_hz)),
      odometry_tick_(Every(options.odometry_hz)),
      camera_tick_(Every(options.camera_hz)),
      ladar_tick_(Every(options.ladar_hz)),
      wall_start_(std::chrono::steady_clock::now()) {
  for (int c = 0; c < robot::kNumCameras; ++c) {
    Camera& cam = cameras_[c];
    cam.command = std::make_unique<dds::Reader<msgs::PanTiltCommand>>(
        participant, topics::PanTiltCommand(robot_, Side(c)), QosProfile::CommandReader(),
        Wakes(wake_));
    cam.image = std::make_unique<dds::Writer<msgs::Image>>(
        participant, topics::CameraImage(robot_, Side(c)), QosProfile::Images());
    cam.state = std::make_unique<dds::Writer<msgs::PanTiltState>>(
        participant, topics::PanTiltState(robot_, Side(c)), QosProfile::SensorData());
    cam.frame_id = robot_ + "/camera_" + std::string(topics::to_string(Side(c)));
  }
}

std::int64_t BridgeNode::SinceStartNs() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() -
                                                              wall_start_)
      .count();
}

bool BridgeNode::Wait(std::chrono::milliseconds max_wait, int fd) {
  std::int64_t wait_ns = std::chrono::nanoseconds(max_wait).count();
  const std::int64_t wall = WallNs();
  if (const auto due = watchdog_.due_ns()) wait_ns = std::min(wait_ns, *due - wall);
  if (options_.clock == ClockSource::kWall) {
    // The next sensor due on the node's own clock (the wall clock since the node started).
    const std::int64_t now = SinceStartNs();
    for (const auto* tick : {&sonar_tick_, &odometry_tick_, &camera_tick_, &ladar_tick_}) {
      if (*tick) wait_ns = std::min(wait_ns, (*tick)->next_ns() - now);
    }
  }
  return wake_.Wait(std::chrono::nanoseconds(std::max<std::int64_t>(0, wait_ns)), fd);
}

void BridgeNode::UpdateClock() {
  if (options_.clock == ClockSource::kWall) {
    now_ns_ = SinceStartNs();
    return;
  }
  for (const msgs::Clock& c : clock_.Take()) {
    const std::int64_t t = dds::ToNanoseconds(c.clock);
    if (!now_ns_ || t > *now_ns_) now_ns_ = t;
  }
}

void BridgeNode::ApplyCommands() {
  const std::vector<msgs::Twist> cmds = cmd_vel_.Take();
  const std::int64_t wall = WallNs();
  if (!cmds.empty()) {
    backend_.SetCommand(dds::ToCore(cmds.back()));
    watchdog_.OnCommand(wall);
  }
  if (watchdog_.StopDue(wall)) {
    backend_.Stop();
    spdlog::warn("{}: no drive command for {} s: base stopped", robot_,
                 options_.command_deadline_s);
  }
  for (int c = 0; c < robot::kNumCameras; ++c) {
    Camera& cam = cameras_[c];
    const std::vector<msgs::PanTiltCommand> pans = cam.command->Take();
    if (pans.empty() || !std::isfinite(pans.back().pan)) continue;
    // A pan target is a position: the same target again changes nothing at the unit.
    if (cam.pan_sent && *cam.pan_sent == pans.back().pan) continue;
    backend_.SetPan(c, pans.back().pan);
    cam.pan_sent = pans.back().pan;
  }
}

void BridgeNode::PublishSonar() {
  const robot::Stamped<robot::SonarRing> ring = backend_.ReadSonar();
  sonar_.Write(
      dds::ToMsg(ring.value, sonar_layout_, dds::MakeHeader(ring.stamp_ns, robot_ + "/base_link")));
}

void BridgeNode::PublishOdometry() {
  const robot::Stamped<Odometry2D> odo = backend_.ReadOdometry();
  odometry_.Write(dds::ToMsg(odo.value, dds::MakeHeader(odo.stamp_ns, robot_ + "/odom"),
                             robot_ + "/base_link"));
  const robot::Stamped<double> yaw = backend_.ReadCompass();
  compass_.Write(dds::ToCompassMsg(yaw.value, dds::MakeHeader(yaw.stamp_ns, robot_ + "/base_link")));
  msgs::PositionReport report;
  report.header = dds::MakeHeader(odo.stamp_ns, "map");
  report.robot = robot_;
  report.source = msgs::ReportSource_Constants::ODOMETRY;
  report.x = odo.value.pose.x_m;
  report.y = odo.value.pose.y_m;
  report.yaw = odo.value.pose.yaw_rad;
  position_.Write(report);
  report.header = dds::MakeHeader(yaw.stamp_ns, "map");
  report.source = msgs::ReportSource_Constants::COMPASS;
  report.x = report.y = 0;
  report.yaw = yaw.value;
  position_.Write(report);
}

void BridgeNode::PublishCamera(int camera) {
  Camera& cam = cameras_[camera];
  if (cam.image->events().counts().matched == 0) {
    // Nobody reads the images: no frame is grabbed. The mount's state still goes out at the
    // camera rate, as a pan-tilt unit's joint state does whether or not its camera is read
    // (the behavior pairs frames with it; recorders and tools expect the topic's rate).
    const robot::Stamped<double> pan = backend_.ReadPan(camera);
    cam.state->Write(MountState(pan.stamp_ns, pan.value, cam.frame_id));
    return;
  }
  msgs::Image& image = cam.message;
  msgs::PanTiltState state;
  if (packed_) {
    const PackedFrameInfo frame = packed_->GrabPackedFrame(camera, image.data);
    image.header = dds::MakeHeader(frame.stamp_ns, cam.frame_id);
    image.height = static_cast<std::uint32_t>(frame.rows);
    image.width = static_cast<std::uint32_t>(frame.cols);
    image.encoding = "rgb8";
    image.step = 3 * image.width;
    state = MountState(frame.stamp_ns, frame.pan_rad, cam.frame_id);
  } else {
    const robot::CameraFrame frame = backend_.GrabFrame(camera);
    image = dds::ToImageMsg(frame.rgb, dds::MakeHeader(frame.stamp_ns, cam.frame_id));
    state = MountState(frame.stamp_ns, frame.pan_rad, cam.frame_id);
  }
  cam.state->Write(state);
  cam.image->Write(image);
  ++cam.frames;
}

void BridgeNode::PublishLadar() {
  const std::optional<robot::Stamped<robot::LadarScan>> scan = backend_.ReadLadar();
  if (!scan) return;
  scan_.Write(dds::ToMsg(scan->value, dds::MakeHeader(scan->stamp_ns, robot_ + "/laser")));
}

void BridgeNode::PublishDue() {
  if (!now_ns_) return;  // no clock yet
  const std::int64_t now = *now_ns_;
  if (Due(sonar_tick_, now)) PublishSonar();
  if (Due(odometry_tick_, now)) PublishOdometry();
  if (Due(camera_tick_, now)) {
    for (int c = 0; c < robot::kNumCameras; ++c) PublishCamera(c);
  }
  if (Due(ladar_tick_, now)) PublishLadar();
}

bool BridgeNode::Spin(std::chrono::milliseconds max_wait, int fd) {
  const bool fd_ready = Wait(max_wait, fd);
  UpdateClock();
  ApplyCommands();
  PublishDue();
  return fd_ready;
}

}  // namespace overwatch::nodes
