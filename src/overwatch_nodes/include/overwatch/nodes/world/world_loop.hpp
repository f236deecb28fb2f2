#pragma once
// The world process's main loop: paced physics steps of the shared sim::World, the bridges'
// requests served between steps, the sim clock handed to a sink (the DDS clock writer in
// overwatch_world; a recorder in tests). No DDS here.
//
// Time: sim time starts at 0 and is held there until `ready()` is true (e.g. every bridge
// connected); from then on it advances in steps of pacer.step_s at pacer.rtf x wall time.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "overwatch/nodes/world/pacer.hpp"
#include "overwatch/nodes/world/world_server.hpp"
#include "overwatch/sim/world.hpp"

namespace overwatch::nodes::world {

struct WorldLoopOptions {
  PacerOptions pacer;
  double clock_period_s = 0.01;  // sim seconds between clock samples, [step_s, 1]; rounded up
                                 // to whole steps
  double hold_clock_period_s = 0.1;  // wall seconds between clock samples while held, (0, 10]
  // Running: also a clock sample at the first step this many wall seconds after the previous
  // sample, so that a low rtf does not leave the nodes without a clock for longer (their
  // clock-stale rules are in wall time); 0 = off; [0, 10].
  double clock_max_gap_s = 0;
  double truth_period_s = 0.1;   // sim seconds between truth samples, [step_s, 10]
  double max_sim_time_s = 0;     // stop at this sim time; 0 = run until shut down; [0, 1e6]
  // Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

struct WorldLoopHooks {
  std::function<bool()> ready = [] { return true; };           // start gate, polled while held
  std::function<void(std::int64_t sim_ns)> clock = [](std::int64_t) {};
  // At the start and every truth_period_s, once per robot: sim time, robot, its ground truth.
  std::function<void(double t_s, const std::string&, const sim::GroundTruth&)> truth =
      [](double, const std::string&, const sim::GroundTruth&) {};
  // About once per wall second: a one-line status for the operator.
  std::function<void(const std::string&)> progress = [](const std::string&) {};
};

struct WorldRunSummary {
  double sim_time_s = 0;
  double wall_time_s = 0;   // from the start gate opening to the end
  double lost_s = 0;        // sim time the pacer dropped because the machine fell behind
  int bridge_disconnects = 0;
  bool reached_max_sim_time = false;
};

class WorldLoop {
 public:
  // All references are borrowed and must outlive the loop. Throws std::invalid_argument for
  // invalid options.
  WorldLoop(sim::World& world, WorldServer& server, const WorldLoopOptions& options,
            WorldLoopHooks hooks);

  // Runs until shutdown_fd becomes readable (not read) or max_sim_time_s is reached.
  WorldRunSummary Run(int shutdown_fd);

 private:
  bool Hold(int shutdown_fd);  // false when shut down while held
  void StepOnce();
  void PublishClock();
  std::string Status(double wall_s) const;

  sim::World& world_;
  WorldServer& server_;
  WorldLoopOptions options_;
  WorldLoopHooks hooks_;
  std::int64_t clock_every_ = 1;  // steps
  std::int64_t truth_every_ = 1;  // steps
  std::int64_t steps_ = 0;
  std::int64_t last_clock_wall_ns_ = 0;
};

}  // namespace overwatch::nodes::world
