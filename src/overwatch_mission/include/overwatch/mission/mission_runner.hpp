#pragma once
// One `overwatch mission` run in one process: the simulated World, one Controller per robot and
// the in-process MessageChannel, ticked on sim time at the rates of MissionOptions. Each robot
// is sampled and commanded through the robot interface (robot::Robot, a sim::SimulatedRobot):
// the same path into the World as the DDS deployment's world server.
//
// Contract: deterministic. The same arena, options, seed, factory and drop hook give the same
// MissionResult (except wall_time_s) whether or not pictures are written and however fast the
// machine is; pictures only read frames the behaviors asked for anyway.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/mission/controller.hpp"
#include "overwatch/mission/message_channel.hpp"
#include "overwatch/mission/mission_metrics.hpp"
#include "overwatch/mission/mission_options.hpp"
#include "overwatch/mission/mission_result.hpp"
#include "overwatch/util/periodic.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/simulated_robot.hpp"
#include "overwatch/sim/world.hpp"

namespace overwatch::mission {

class MissionPictures;

struct Progress {
  double sim_time_s = 0;
  double wall_time_s = 0;
  std::vector<std::pair<std::string, behavior::State>> states;  // arena order
  std::uint64_t messages_sent = 0;
  bool final = false;  // the last call, after the run ended
};
using ProgressFn = std::function<void(const Progress&)>;

class MissionRunner {
 public:
  // out_dir: where pictures go (created if missing); empty: no pictures.
  // Throws std::invalid_argument for invalid options (robot configs included), and whatever
  // World throws for an arena it rejects (a start inside a wall for its robot size).
  MissionRunner(const sim::Arena& arena, const MissionOptions& options, std::uint64_t seed,
                ControllerFactory factory = DefaultControllerFactory(), std::string out_dir = {});
  ~MissionRunner();
  MissionRunner(const MissionRunner&) = delete;
  MissionRunner& operator=(const MissionRunner&) = delete;

  // Install drop hooks here before Run for lost-message experiments.
  MessageChannel& channel() { return channel_; }
  CoverChannel& cover_channel() { return cover_channel_; }
  void SetProgress(ProgressFn fn) { progress_ = std::move(fn); }
  // Test hook, a teammate lost: from sim time at_s on, `robot` is frozen (zero command), its
  // behavior is no longer stepped, so it sends nothing more; each teammate is told it is lost
  // lease_s later (the k-th teammate in arena order k * 0.1 s after that, so they learn it at
  // different times, as with DDS liveliness). The run then ends when every other robot is in
  // END, and the silenced robot's own outcome is not a failure. Throws std::out_of_range for an
  // unknown robot. Call before Run.
  void SilenceAt(const std::string& robot, double at_s, double lease_s = 2.0);

  // Runs to the end (every robot in END, or max sim time) and reports. Call once.
  MissionResult Run();

  // Finer control for tests: one event of the loop (sensors, behaviors, physics up to the next
  // event). Returns false once the run is over.
  bool Tick();
  MissionResult Result() const;

  double time_s() const { return static_cast<double>(now_ns_) / 1e9; }  // correctly rounded
  const sim::World& world() const { return *world_; }
  const MissionMetrics& metrics() const { return metrics_; }
  behavior::State state(const std::string& robot) const;

 private:
  struct Robot {
    std::string name;
    std::unique_ptr<sim::SimulatedRobot> body;  // this robot in the World
    std::unique_ptr<Controller> controller;
    behavior::Inputs pending;   // sensor samples gathered since the last Step
    behavior::Outputs last;     // held until the next Step
    std::array<std::optional<robot::CameraFrame>, robot::kNumCameras> latest_frames;
    int collisions = 0;         // the World's count after the last physics step
    std::optional<std::int64_t> silence_ns;  // SilenceAt
    std::vector<std::string> told_lost;      // teammates this robot was told are lost
  };
  void SampleSensors();
  void StepBehaviors();
  void StepPhysics(std::int64_t until_ns);
  void Pace() const;
  void ReportProgress(bool final);
  bool Done() const;
  std::int64_t NextEventNs() const;
  RobotResult RobotOutcome(const Robot& robot) const;
  bool Silenced(const Robot& robot) const { return robot.silence_ns && now_ns_ >= *robot.silence_ns; }
  void TellLost(std::size_t index, Robot& robot);
  std::int64_t lease_ns_ = 0;
  double endpoint_radius_m_ = 0;  // the team's (end_slots.hpp TeamEndpointRadius)

  const sim::Arena& arena_;
  MissionOptions options_;
  std::uint64_t seed_;
  std::unique_ptr<sim::World> world_;
  std::vector<Robot> robots_;
  MessageChannel channel_;
  CoverChannel cover_channel_;  // teammates' cover sightings (rt/map/cover in the deployment)
  MissionMetrics metrics_;
  std::unique_ptr<MissionPictures> pictures_;
  util::Periodic physics_, behavior_, sonar_, odometry_, camera_;
  std::optional<util::Periodic> ladar_;
  std::int64_t now_ns_ = 0;
  std::int64_t max_ns_;
  double next_progress_s_ = 0;
  bool finished_ = false;
  std::uint64_t frames_rendered_ = 0;
  std::uint64_t behavior_steps_ = 0;
  std::string arena_map_png_;
  ProgressFn progress_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace overwatch::mission
