#include "overwatch/nodes/behavior/behavior_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"
#include "overwatch/nodes/util/wall_clock.hpp"

namespace overwatch::nodes {
namespace {

namespace topics = dds::topics;
using dds::QosProfile;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kPanHistory = 32;

topics::CameraSide Side(int camera) {
  return camera == 0 ? topics::CameraSide::kLeft : topics::CameraSide::kRight;
}

ResumeGuardOptions ResumeOptions(const BehaviorDdsOptions& o) {
  const std::int64_t lease_ns = std::chrono::nanoseconds(o.liveliness_lease).count();
  ResumeGuardOptions r;
  r.settle_ns = lease_ns / 2;
  r.deadline_ns = lease_ns * std::max(1, o.resume_deadline_leases);
  return r;
}

std::string HoldEnd(ResumeVerdict v, const ResumeGuard& guard, const TeamMonitor& team) {
  if (v == ResumeVerdict::kPresumeLost) {
    std::string names;
    for (const std::string& n : guard.presumed_lost()) names += (names.empty() ? "" : ",") + n;
    return "no fresh word from " + names + ": presumed lost (teammates: " + team.Summary() + ")";
  }
  return "fresh evidence about every teammate (" + team.Summary() + ")";
}

dds::EventCallbacks Wakes(WakeSet& wake) {
  dds::EventCallbacks callbacks;
  callbacks.on_data = wake.Notifier();
  return callbacks;
}

QosProfile MessageQos(std::chrono::milliseconds lease) {
  return QosProfile::Messages().WithLivelinessLease(lease);
}

// The pan with this stamp, else the newest one before it, else the newest; 0 with no history.
double PanAt(const std::deque<std::pair<std::int64_t, double>>& pans, std::int64_t stamp_ns) {
  for (auto it = pans.rbegin(); it != pans.rend(); ++it) {
    if (it->first <= stamp_ns) return it->second;
  }
  return pans.empty() ? 0.0 : pans.back().second;
}

}  // namespace

BehaviorNode::BehaviorNode(const dds::Participant& participant, BehaviorDriver& driver,
                           report::BehaviorLogWriter* log, const BehaviorDdsOptions& options)
    : participant_(participant),
      driver_(driver),
      log_(log),
      options_(options),
      robot_(driver.options().robot),
      clock_(participant, std::string(topics::kClock), QosProfile::Clock(), Wakes(wake_)),
      sonar_(participant, topics::Sonar(robot_), QosProfile::SensorData()),
      compass_(participant, topics::Compass(robot_), QosProfile::SensorData()),
      odometry_(participant, topics::Odometry(robot_), QosProfile::SensorData()),
      cmd_vel_(participant, topics::CmdVel(robot_), QosProfile::Commands()),
      message_(participant, topics::Message(robot_), MessageQos(options.liveliness_lease)),
      started_(Clock::now()),
      last_clock_(started_),
      resume_(ResumeOptions(options), driver.options().team),
      heartbeat_(std::chrono::nanoseconds(options.heartbeat).count(),
                 std::chrono::nanoseconds(options.clock_stale).count(),
                 std::chrono::nanoseconds(options.liveliness_lease).count(), resume_) {
  for (const std::string& mate : driver.options().team) {
    // Requests the lease: only then do the vendors report the writers' liveliness.
    teammates_.push_back({mate, std::make_unique<dds::Reader<msgs::RobotMessage>>(
                                    participant, topics::Message(mate),
                                    MessageQos(options.liveliness_lease))});
  }
  WantFrames(driver.last().want_frames);  // the behavior's default before its first tick
  for (int c = 0; c < robot::kNumCameras; ++c) {
    cameras_[c].state = std::make_unique<dds::Reader<msgs::PanTiltState>>(
        participant, topics::PanTiltState(robot_, Side(c)), QosProfile::SensorData());
    cameras_[c].command = std::make_unique<dds::Writer<msgs::PanTiltCommand>>(
        participant, topics::PanTiltCommand(robot_, Side(c)), QosProfile::Commands());
  }
  if (driver.options().use_ladar) {
    scan_ = std::make_unique<dds::Reader<msgs::LaserScan>>(participant, topics::Scan(robot_),
                                                           QosProfile::SensorData());
  }
  if (driver.options().share_cover) cover_.emplace(participant, robot_);
}

void BehaviorNode::WantFrames(const std::array<bool, robot::kNumCameras>& want) {
  for (int c = 0; c < robot::kNumCameras; ++c) {
    Camera& cam = cameras_[c];
    if (want[c] && !cam.image) {
      cam.image = std::make_unique<dds::Reader<msgs::Image>>(
          participant_, topics::CameraImage(robot_, Side(c)), QosProfile::Images());
      ++cam.readers_made;
    } else if (!want[c] && cam.image) {
      cam.image.reset();  // the bridge stops grabbing this camera once it sees the reader go
    }
  }
}

bool BehaviorNode::UpdateClock(std::chrono::milliseconds max_wait, int fd) {
  const std::int64_t due_ns = heartbeat_.next_due_ns();
  std::int64_t wait_ns = std::chrono::nanoseconds(max_wait).count();
  if (due_ns != std::numeric_limits<std::int64_t>::max()) {
    wait_ns = std::min(wait_ns, due_ns - WallNs());
  }
  wake_.Wait(std::chrono::nanoseconds(std::max<std::int64_t>(0, wait_ns)), fd);
  bool advanced = false;
  const std::vector<msgs::Clock> samples = clock_.Take();
  const std::int64_t wall_ns = WallNs();
  for (const msgs::Clock& c : samples) {
    const std::int64_t t = dds::ToNanoseconds(c.clock);
    resume_.OnClock(t, wall_ns);
    if (!now_ns_ || t > *now_ns_) {
      now_ns_ = t;
      advanced = true;
    }
  }
  if (!samples.empty()) {  // a held clock is still a live world
    last_clock_ = Clock::now();
    heartbeat_.OnClockSample(wall_ns);
  }
  return advanced;
}

void BehaviorNode::TakeFrames(int camera) {
  Camera& cam = cameras_[camera];
  for (const msgs::PanTiltState& s : cam.state->Take()) {
    cam.pans.emplace_back(dds::ToNanoseconds(s.header.stamp), s.pan);
    if (cam.pans.size() > kPanHistory) cam.pans.pop_front();
  }
  if (!cam.image) return;  // the behavior does not want this camera
  std::vector<msgs::Image> images = cam.image->Take();
  if (images.empty()) return;
  std::optional<cv::Mat> rgb = dds::ToRgbMat(images.back());
  if (!rgb) return;  // not an image this node can read: as if none arrived
  robot::CameraFrame frame;
  frame.rgb = std::move(*rgb);
  frame.stamp_ns = dds::ToNanoseconds(images.back().header.stamp);
  frame.pan_rad = PanAt(cam.pans, frame.stamp_ns);
  driver_.OnFrame(camera, std::move(frame));
}

void BehaviorNode::TakeSensors() {
  const auto sonar = sonar_.Take();
  if (!sonar.empty()) driver_.OnSonar(dds::ToCore(sonar.back()));
  const auto compass = compass_.Take();
  if (!compass.empty() && std::isfinite(compass.back().yaw)) driver_.OnCompass(compass.back().yaw);
  const auto odometry = odometry_.Take();
  if (!odometry.empty()) driver_.OnOdometry(dds::ToCore(odometry.back()));
  if (scan_) {
    const auto scans = scan_->Take();
    if (!scans.empty()) driver_.OnLadar(dds::ToCore(scans.back()));
  }
  for (int c = 0; c < robot::kNumCameras; ++c) TakeFrames(c);
}

void BehaviorNode::TakeMessages() {
  for (Teammate& mate : teammates_) {
    driver_.OnTeammateLiveliness(mate.name, mate.line->events().counts().alive_writers);
    for (const msgs::RobotMessage& m : mate.line->Take()) {
      const protocol::RobotMessage message = dds::ToCore(m);
      driver_.OnTeammateMessage(mate.name, message);
      resume_.OnMessage(mate.name, message.stamp_ns);
      if (log_) log_->Received(now_s(), message);
    }
  }
}

void BehaviorNode::TakeCover() {
  if (!cover_) return;
  driver_.OnTeammateCover(cover_->TakeOthers());
  std::map<std::string, std::uint64_t> dropped = cover_->counts().defects;
  dropped["robot is not a teammate"] = driver_.cover_not_teammate();
  for (const auto& [why, n] : dropped) {
    std::uint64_t& seen = cover_dropped_seen_[why];
    if (WarnDue(seen, n)) {
      spdlog::warn("{}: t={:.2f} s dropped a cover sighting on {}: {} ({} so far)", robot_,
                   now_s(), topics::kMapCover, why, n);
    }
    seen = n;
  }
}

std::string BehaviorNode::CoverSummary() const {
  if (!cover_) {
    return "cover sharing off" +
           (cover_unshared_ ? ", " + std::to_string(cover_unshared_) + " sightings NOT sent"
                            : std::string());
  }
  const CoverLinkCounts& c = cover_->counts();
  return "cover: sent " + std::to_string(c.sent) + ", received " + std::to_string(c.received) +
         ", dropped " + std::to_string(c.defective()) + " defective, " +
         std::to_string(driver_.cover_not_teammate()) + " not a teammate's";
}

void BehaviorNode::PublishCommands(const behavior::Outputs& out) {
  cmd_vel_.Write(dds::ToMsg(out.cmd_vel));
  const std::int64_t wall_ns = WallNs();
  const std::int64_t refresh_ns = std::chrono::nanoseconds(options_.pan_refresh).count();
  for (int c = 0; c < robot::kNumCameras; ++c) {
    Camera& cam = cameras_[c];
    const bool same = cam.pan_published && *cam.pan_published == out.pan_cmd_rad[c];
    if (same && wall_ns - cam.pan_published_ns < refresh_ns) continue;
    cam.pan_published = out.pan_cmd_rad[c];
    cam.pan_published_ns = wall_ns;
    msgs::PanTiltCommand cmd;
    cmd.header = dds::MakeHeader(now_ns_.value_or(0), robot_ + "/camera_" +
                                                          std::string(topics::to_string(Side(c))) +
                                                          "_mount");
    cmd.pan = out.pan_cmd_rad[c];
    cam.command->Write(cmd);
  }
  heartbeat_.OnPublished(wall_ns);
}

void BehaviorNode::CheckRunning() {
  const std::int64_t wall_ns = WallNs();
  if (heartbeat_.OnLoop(wall_ns)) {
    resume_.Start(wall_ns);
    spdlog::warn("{}: t={:.2f} s this node did not run for over {} ms: holding the robot stopped "
                 "until there is fresh word of every teammate (what it knew is that old)", robot_,
                 now_s(), options_.liveliness_lease.count());
  }
}

void BehaviorNode::CheckResume() {
  const ResumeVerdict v = resume_.Poll(WallNs(), driver_.team().statuses());
  if (v != ResumeVerdict::kResume && v != ResumeVerdict::kPresumeLost) return;
  if (v == ResumeVerdict::kPresumeLost) {
    for (const std::string& mate : resume_.presumed_lost()) driver_.OnTeammatePresumedLost(mate);
  }
  spdlog::warn("{}: t={:.2f} s hold ended after {} ms: {}", robot_, now_s(),
               resume_.last_hold_ns() / 1000000, HoldEnd(v, resume_, driver_.team()));
}

void BehaviorNode::Heartbeat() {
  const std::int64_t wall_ns = WallNs();
  const bool stale = heartbeat_.clock_stale(wall_ns);
  if (stale != holding_) {
    if (stale) {
      spdlog::warn("{}: t={:.2f} s no clock for {} ms: holding the robot stopped", robot_, now_s(),
                   options_.clock_stale.count());
    } else {
      spdlog::info("{}: t={:.2f} s clock back: commands resume", robot_, now_s());
    }
    holding_ = stale;
  }
  switch (heartbeat_.Due(wall_ns)) {
    case Repeat::kLastCommands: PublishCommands(driver_.last()); break;
    case Repeat::kStop:
      StopRobot();
      heartbeat_.OnPublished(wall_ns);
      break;
    case Repeat::kNothing: break;
  }
}

void BehaviorNode::Publish(const behavior::Outputs& out) {
  PublishCommands(out);
  for (const protocol::RobotMessage& m : out.outbox) {
    message_.Write(dds::ToMsg(m));
    if (log_) log_->Sent(now_s(), m);
  }
  if (cover_) {
    cover_->Publish(out.cover_outbox);
  } else if (!out.cover_outbox.empty()) {
    if (cover_unshared_ == 0) {
      spdlog::warn("{}: t={:.2f} s the behavior queued cover sightings with sharing off: not sent",
                   robot_, now_s());
    }
    cover_unshared_ += out.cover_outbox.size();
  }
  if (out.cover_choice) {
    const std::string choice = behavior::ToJson(*out.cover_choice);
    if (log_) log_->CoverChoice(now_s(), choice);
    spdlog::debug("{}: t={:.2f} s cover_choice {}", robot_, now_s(), choice);
  }
  if (log_) log_->Tick({now_s(), out.state, out.cmd_vel});
  if (out.state != state_) {
    spdlog::info("{}: t={:.2f} s state {}", robot_, now_s(), behavior::to_string(out.state));
    state_ = out.state;
  }
}

void BehaviorNode::StopRobot() {
  cmd_vel_.Write(dds::ToMsg(Twist2D{}));
}

std::optional<report::EndReason> BehaviorNode::ClockLost() const {
  const auto now = Clock::now();
  if (!now_ns_ && now - started_ > options_.start_timeout) return report::EndReason::kSensorsLost;
  if (now_ns_ && now - last_clock_ > options_.clock_timeout) return report::EndReason::kSensorsLost;
  return std::nullopt;
}

std::optional<report::EndReason> BehaviorNode::Spin(std::chrono::milliseconds max_wait, int fd) {
  CheckRunning();
  const bool advanced = UpdateClock(max_wait, fd);
  TakeSensors();
  TakeMessages();
  TakeCover();
  CheckRunning();  // frozen while waiting or taking: no tick on what came before
  CheckResume();
  std::optional<report::EndReason> end = ClockLost();
  if (advanced && !end && !resume_.holding()) {
    const DriverStep step = driver_.Step(*now_ns_);
    if (step.outputs) {
      behavior::Outputs out = *step.outputs;
      // The tick that ends the node commands a stop: its drive command, published just before
      // the final stop, would otherwise drive the base until the bridge takes the stop.
      if (step.end) out.cmd_vel = Twist2D{};
      Publish(out);
      heartbeat_.OnTick();
      WantFrames(out.want_frames);
    }
    end = step.end;
  }
  if (!end) Heartbeat();
  if (end) {
    StopRobot();
    if (log_) log_->End(now_s(), *end);
  }
  return end;
}

}  // namespace overwatch::nodes
