#include "overwatch/mission/mission_runner.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/mission/mission_pictures.hpp"

namespace overwatch::mission {
namespace {

using behavior::State;

std::vector<std::string> RobotNames(const sim::Arena& arena) {
  std::vector<std::string> names;
  for (const auto& start : arena.robots) names.push_back(start.name);
  return names;
}

// SplitMix64 step: decorrelates the channel's random stream from the World's, which is seeded
// with the mission seed itself.
std::uint64_t DeriveSeed(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

ChannelOptions SeededChannel(const MissionOptions& options, std::uint64_t seed) {
  options.Validate();  // first use of the options: reject them before anything is built
  ChannelOptions channel = options.channel;
  channel.seed = options.channel_seed.value_or(DeriveSeed(seed));
  return channel;
}

// The cover sightings' channel: the same delay, jitter and loss, its own random stream (so that
// sharing on or off never shifts the message channel's losses).
ChannelOptions CoverChannelOptions(const MissionOptions& options, std::uint64_t seed) {
  ChannelOptions channel = SeededChannel(options, seed);
  channel.seed = DeriveSeed(channel.seed ^ 0xC0BE5ull);
  return channel;
}

}  // namespace

MissionRunner::MissionRunner(const sim::Arena& arena, const MissionOptions& options,
                             std::uint64_t seed, ControllerFactory factory, std::string out_dir)
    : arena_(arena),
      options_(options),
      seed_(seed),
      channel_(RobotNames(arena), SeededChannel(options, seed)),
      cover_channel_(RobotNames(arena), CoverChannelOptions(options, seed)),
      metrics_(RobotNames(arena), arena.cover, options.metrics),
      physics_(options.rates.physics_hz),
      behavior_(options.rates.behavior_hz),
      sonar_(options.rates.sonar_hz),
      odometry_(options.rates.odometry_hz),
      camera_(options.rates.camera_hz),
      max_ns_(std::llround(options.max_sim_time_s * 1e9)) {
  sim::ValidateTeam(arena);
  endpoint_radius_m_ = behavior::TeamEndpointRadius(options.endpoint_radius_m, arena.robots.size());
  if (options.rates.ladar_hz > 0) ladar_.emplace(options.rates.ladar_hz);
  world_ = std::make_unique<sim::World>(arena, options.sim, options.robots, seed);
  const auto names = RobotNames(arena);
  for (const auto& name : names) {
    RobotSetup setup{name, {}, &arena_, &options_};
    std::copy_if(names.begin(), names.end(), std::back_inserter(setup.companions),
                 [&name](const std::string& other) { return other != name; });
    Robot robot;
    robot.name = name;
    robot.body = std::make_unique<sim::SimulatedRobot>(*world_, name);
    robot.controller = factory(setup);
    robots_.push_back(std::move(robot));
  }
  if (!out_dir.empty()) {
    pictures_ = std::make_unique<MissionPictures>(std::move(out_dir), arena_, options.write_frames);
  }
  wall_start_ = std::chrono::steady_clock::now();
}

MissionRunner::~MissionRunner() = default;

void MissionRunner::SilenceAt(const std::string& robot, double at_s, double lease_s) {
  for (auto& r : robots_) {
    if (r.name != robot) continue;
    r.silence_ns = std::llround(at_s * 1e9);
    lease_ns_ = std::llround(lease_s * 1e9);
    return;
  }
  throw std::out_of_range("MissionRunner: unknown robot '" + robot + "'");
}

void MissionRunner::TellLost(std::size_t index, Robot& robot) {
  for (const auto& other : robots_) {
    if (&other == &robot || !other.silence_ns) continue;
    const std::int64_t due = *other.silence_ns + lease_ns_ + static_cast<std::int64_t>(index) * 100'000'000;
    const bool told = std::find(robot.told_lost.begin(), robot.told_lost.end(), other.name) !=
                      robot.told_lost.end();
    if (now_ns_ < due || told) continue;
    robot.told_lost.push_back(other.name);
    robot.pending.lost_teammates.push_back(other.name);
  }
}

behavior::State MissionRunner::state(const std::string& robot) const {
  for (const auto& r : robots_) {
    if (r.name == robot) return r.last.state;
  }
  throw std::out_of_range("MissionRunner: unknown robot '" + robot + "'");
}

void MissionRunner::SampleSensors() {
  const bool sonar = sonar_.Due(now_ns_);
  const bool odometry = odometry_.Due(now_ns_);
  const bool camera = camera_.Due(now_ns_);
  const bool ladar = ladar_ && ladar_->Due(now_ns_);
  for (auto& robot : robots_) {
    robot::Robot& sensors = *robot.body;  // through the interface, as a bridge samples
    if (sonar) robot.pending.sonar = sensors.ReadSonar().value;
    if (odometry) {
      robot.pending.compass_yaw_rad = sensors.ReadCompass().value;
      robot.pending.odometry = sensors.ReadOdometry().value;
    }
    if (ladar) {
      if (auto scan = sensors.ReadLadar()) robot.pending.ladar = std::move(scan->value);
    }
    for (int c = 0; camera && c < robot::kNumCameras; ++c) {
      if (!robot.last.want_frames[c]) continue;
      robot.pending.frames[c] = sensors.GrabFrame(c);
      ++frames_rendered_;
      robot.latest_frames[c] = robot.pending.frames[c];
    }
  }
  if (sonar) sonar_.Done(now_ns_);
  if (odometry) odometry_.Done(now_ns_);
  if (camera) camera_.Done(now_ns_);
  if (ladar) ladar_->Done(now_ns_);
}

void MissionRunner::StepBehaviors() {
  // Every inbox is collected before any robot steps, so that with zero delay each robot hears
  // the other's messages on the next behavior tick whatever the arena order.
  const double t_s = time_s();
  for (auto& robot : robots_) {
    robot.pending.inbox = channel_.Receive(robot.name, now_ns_);
    robot.pending.cover_inbox = cover_channel_.Receive(robot.name, now_ns_);
  }
  for (std::size_t index = 0; index < robots_.size(); ++index) {
    Robot& robot = robots_[index];
    if (Silenced(robot)) {
      robot.body->SetCommand({});
      robot.pending = behavior::Inputs{};
      continue;
    }
    TellLost(index, robot);
    for (const auto& message : robot.pending.inbox) metrics_.OnReceive(t_s, robot.name, message);
    robot.pending.now_ns = now_ns_;
    behavior::Outputs out = robot.controller->Step(robot.pending);
    ++behavior_steps_;
    robot.pending = behavior::Inputs{};
    robot.body->SetCommand(out.cmd_vel);
    for (int c = 0; c < robot::kNumCameras; ++c) robot.body->SetPan(c, out.pan_cmd_rad[c]);
    for (const auto& message : out.outbox) {
      channel_.Publish(robot.name, message, now_ns_);
      metrics_.OnPublish(t_s, message);
    }
    for (const auto& sighting : out.cover_outbox) {
      cover_channel_.Publish(robot.name, sighting, now_ns_);
    }
    if (out.cover_choice && spdlog::should_log(spdlog::level::debug)) {
      spdlog::debug("{}: t={:.2f} s cover_choice {}", robot.name, t_s,
                    behavior::ToJson(*out.cover_choice));
    }
    if (out.bound_phase != robot.last.bound_phase && spdlog::should_log(spdlog::level::debug)) {
      spdlog::debug("{}: t={:.2f} s bound phase {} -> {}", robot.name, t_s,
                    behavior::to_string(robot.last.bound_phase),
                    behavior::to_string(out.bound_phase));
    }
    const bool changed = out.state != robot.last.state;
    metrics_.OnBehavior(t_s, robot.name, out, robot.body->Truth().pose);
    if (changed && pictures_) {
      pictures_->OnStateChange(t_s, robot.name, robot.last.state, out.state, robot.latest_frames);
    }
    robot.last = std::move(out);
  }
  behavior_.Done(now_ns_);
}

std::int64_t MissionRunner::NextEventNs() const {
  std::int64_t next = std::min({physics_.next_ns(), behavior_.next_ns(), sonar_.next_ns(),
                                odometry_.next_ns(), camera_.next_ns()});
  if (ladar_) next = std::min(next, ladar_->next_ns());
  return std::min(next, max_ns_);
}

void MissionRunner::StepPhysics(std::int64_t until_ns) {
  const double dt_s = static_cast<double>(until_ns - now_ns_) / 1e9;
  world_->Step(dt_s);
  now_ns_ = until_ns;
  std::map<std::string, Twist2D> velocity;
  for (auto& robot : robots_) {
    const sim::GroundTruth truth = robot.body->Truth();
    velocity[robot.name] = truth.velocity;
    if (truth.collisions > robot.collisions) metrics_.OnCollision(time_s(), robot.name, truth.pose);
    robot.collisions = truth.collisions;
  }
  metrics_.OnPhysics(time_s(), dt_s, velocity);
}

bool MissionRunner::Done() const {
  return std::all_of(robots_.begin(), robots_.end(), [this](const Robot& r) {
    return r.last.state == State::kEnd || Silenced(r);
  });
}

void MissionRunner::Pace() const {
  if (options_.realtime_factor <= 0) return;
  const auto target = wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(time_s() /
                                                                      options_.realtime_factor));
  std::this_thread::sleep_until(target);  // pacing to the wall clock, the --realtime contract
}

void MissionRunner::ReportProgress(bool final) {
  if (!progress_ || (!final && time_s() < next_progress_s_)) return;
  while (next_progress_s_ <= time_s()) next_progress_s_ += options_.progress_every_s;
  Progress p;
  p.sim_time_s = time_s();
  p.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  for (const auto& robot : robots_) p.states.emplace_back(robot.name, robot.last.state);
  p.messages_sent = channel_.counts().sent;
  p.final = final;
  progress_(p);
}

bool MissionRunner::Tick() {
  if (finished_) return false;
  if (now_ns_ < max_ns_) {
    SampleSensors();
    if (behavior_.Due(now_ns_)) StepBehaviors();
    if (physics_.Due(now_ns_)) physics_.Done(now_ns_);
    ReportProgress(false);
  }
  if (Done() || now_ns_ >= max_ns_) {
    finished_ = true;
    metrics_.Finish(time_s());
    ReportProgress(true);
    return false;
  }
  StepPhysics(NextEventNs());
  Pace();
  return true;
}

MissionResult MissionRunner::Run() {
  while (Tick()) {
  }
  if (pictures_) arena_map_png_ = pictures_->WriteArenaMap(metrics_, endpoint_radius_m_);
  return Result();
}


RobotResult MissionRunner::RobotOutcome(const Robot& robot) const {
  const sim::GroundTruth truth = robot.body->Truth();
  const RobotRecord& record = metrics_.robot(robot.name);
  RobotResult r;
  r.name = robot.name;
  r.final_state = robot.last.state;
  r.bounds = record.bounds;
  r.distance_m = truth.distance_m;
  r.collisions = truth.collisions;
  r.endpoint_distance_m = (truth.pose.position() - arena_.endpoint.at).norm();
  r.reached_endpoint =
      r.final_state == State::kEnd && r.endpoint_distance_m <= endpoint_radius_m_;
  r.end_time_s = record.end_s;
  r.final_pose = truth.pose;
  return r;
}

MissionResult MissionRunner::Result() const {
  MissionResult result;
  result.arena = arena_.name;
  result.arena_file = arena_.source;
  result.seed = seed_;
  result.sim_time_s = time_s();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  for (const auto& robot : robots_) {
    RobotResult r = RobotOutcome(robot);
    if (!Silenced(robot)) {
      const auto failures = RobotFailures(r, result.sim_time_s, endpoint_radius_m_);
      result.failures.insert(result.failures.end(), failures.begin(), failures.end());
    }
    result.robots.push_back(std::move(r));
  }
  result.success = finished_ && result.failures.empty();
  CopyMetrics(metrics_, result);
  result.messages = channel_.counts();
  result.frames_rendered = frames_rendered_;
  result.behavior_steps = behavior_steps_;
  result.arena_map_png = arena_map_png_;
  if (pictures_) result.frame_files = pictures_->frame_files();
  return result;
}

}  // namespace overwatch::mission
