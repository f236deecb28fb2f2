#include "overwatch/nodes/world/world_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "overwatch/nodes/util/wall_clock.hpp"

namespace overwatch::nodes::world {
namespace {

using Clock = std::chrono::steady_clock;

void RequireIn(const char* field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(std::string(field) + " = " + std::to_string(v) + " out of range [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

std::int64_t WholeSteps(double period_s, double step_s) {
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(period_s / step_s - 1e-9)));
}

}  // namespace

void WorldLoopOptions::Validate() const {
  pacer.Validate();
  RequireIn("clock_period_s", clock_period_s, pacer.step_s, 1.0);
  if (!(hold_clock_period_s > 0 && hold_clock_period_s <= 10)) {
    throw std::invalid_argument("hold_clock_period_s = " + std::to_string(hold_clock_period_s) +
                                " out of range (0, 10]");
  }
  RequireIn("clock_max_gap_s", clock_max_gap_s, 0.0, 10.0);
  RequireIn("truth_period_s", truth_period_s, pacer.step_s, 10.0);
  RequireIn("max_sim_time_s", max_sim_time_s, 0.0, 1e6);
}

WorldLoop::WorldLoop(sim::World& world, WorldServer& server, const WorldLoopOptions& options,
                     WorldLoopHooks hooks)
    : world_(world), server_(server), options_(options), hooks_(std::move(hooks)) {
  options_.Validate();
  clock_every_ = WholeSteps(options_.clock_period_s, options_.pacer.step_s);
  truth_every_ = WholeSteps(options_.truth_period_s, options_.pacer.step_s);
}

bool WorldLoop::Hold(int shutdown_fd) {
  const auto period = std::chrono::milliseconds(
      static_cast<int>(std::lround(options_.hold_clock_period_s * 1000)));
  while (!hooks_.ready()) {
    hooks_.clock(world_.time_ns());
    auto until = Clock::now() + period;
    while (Clock::now() < until) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      if (server_.Serve(std::max(left, std::chrono::milliseconds(1)), shutdown_fd)) return false;
    }
  }
  return true;
}

void WorldLoop::PublishClock() {
  hooks_.clock(world_.time_ns());
  last_clock_wall_ns_ = WallNs();
}

void WorldLoop::StepOnce() {
  world_.Step(options_.pacer.step_s);
  ++steps_;
  const bool gap = options_.clock_max_gap_s > 0 &&
                   static_cast<double>(WallNs() - last_clock_wall_ns_) * 1e-9 >=
                       options_.clock_max_gap_s;
  if (steps_ % clock_every_ == 0 || gap) PublishClock();
  if (steps_ % truth_every_ == 0) {
    for (const std::string& robot : world_.robot_names()) {
      hooks_.truth(world_.time_s(), robot, world_.Truth(robot));
    }
  }
}

std::string WorldLoop::Status(double wall_s) const {
  int connected = 0;
  const auto robots = world_.robot_names();
  for (const std::string& r : robots) connected += server_.connected(r) ? 1 : 0;
  char line[160];
  std::snprintf(line, sizeof line, "world: sim %.1f s, wall %.1f s, rtf %.2f, bridges %d/%zu",
                world_.time_s(), wall_s, wall_s > 0 ? world_.time_s() / wall_s : 0.0, connected,
                robots.size());
  return line;
}

WorldRunSummary WorldLoop::Run(int shutdown_fd) {
  WorldRunSummary summary;
  if (!Hold(shutdown_fd)) return summary;
  const std::int64_t start_ns = WallNs();
  Pacer pacer(options_.pacer, start_ns);
  std::int64_t next_progress_ns = start_ns + 1000000000;
  PublishClock();
  for (const std::string& robot : world_.robot_names()) {  // the start of every track
    hooks_.truth(world_.time_s(), robot, world_.Truth(robot));
  }
  for (;;) {
    if (options_.max_sim_time_s > 0 && world_.time_s() >= options_.max_sim_time_s - 1e-9) {
      summary.reached_max_sim_time = true;
      break;
    }
    const std::int64_t now = WallNs();
    if (pacer.StepDue(now)) {
      StepOnce();
      pacer.StepDone();
    }
    if (now >= next_progress_ns) {
      hooks_.progress(Status(static_cast<double>(now - start_ns) * 1e-9));
      next_progress_ns += 1000000000;
    }
    // Serve between steps; when ahead of schedule, this is also where the loop waits.
    const auto wait = std::chrono::milliseconds((pacer.WaitNs(WallNs()) + 999999) / 1000000);
    if (server_.Serve(wait, shutdown_fd)) break;
  }
  summary.sim_time_s = world_.time_s();
  summary.wall_time_s = static_cast<double>(WallNs() - start_ns) * 1e-9;
  summary.lost_s = pacer.lost_s();
  summary.bridge_disconnects = server_.disconnects();
  return summary;
}

}  // namespace overwatch::nodes::world
