// mission_bench: how fast `overwatch mission` runs and how much memory it needs.
//   mission_bench [--arena FILE] [--seeds N] [--camera-size WxH]
// Runs the mission for seeds 1..N (no pictures, no progress) and prints, per run and overall,
// sim_time_s / wall_time_s, then the process's peak RSS (VmHWM of /proc/self/status).
// Exit code 0 when the overall ratio is >= 50 and peak RSS < 200 MB (issue 3 section 5), else 1.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "overwatch/mission/mission_runner.hpp"
#include "overwatch/sim/arena.hpp"

namespace {

// Peak resident set size in MiB; -1 when /proc is not readable.
double PeakRssMiB() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string arena_file = std::string(OVERWATCH_ARENAS_DIR) + "/lab.yaml";
  int seeds = 3;
  int width = 320;
  int height = 240;
  CLI::App app{"mission_bench: sim/wall speed and peak RSS of the mission runner"};
  app.add_option("--arena", arena_file)->capture_default_str();
  app.add_option("--seeds", seeds, "runs with seeds 1..N")->check(CLI::Range(1, 1000));
  app.add_option("--width", width)->check(CLI::Range(16, 4096));
  app.add_option("--height", height)->check(CLI::Range(16, 4096));
  CLI11_PARSE(app, argc, argv);
  try {
    const auto arena = overwatch::sim::LoadArena(arena_file);
    overwatch::mission::MissionOptions options;
    options.sim.camera.width_px = width;
    options.sim.camera.height_px = height;
    double sim_s = 0;
    double wall_s = 0;
    int ok = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      overwatch::mission::MissionRunner runner(arena, options, static_cast<std::uint64_t>(seed));
      const auto r = runner.Run();
      sim_s += r.sim_time_s;
      wall_s += r.wall_time_s;
      ok += r.success ? 1 : 0;
      std::printf("seed %2d: %s  sim %7.1f s  wall %6.2f s  ratio %6.1f\n", seed,
                  r.success ? "success" : "FAILED ", r.sim_time_s, r.wall_time_s,
                  r.sim_time_s / r.wall_time_s);
    }
    const double ratio = sim_s / wall_s;
    const double rss = PeakRssMiB();
    std::printf("%s %dx%d: %d/%d succeeded, sim/wall %.1f, peak RSS %.1f MiB\n",
                arena.name.c_str(), width, height, ok, seeds, ratio, rss);
    return ratio >= 50 && rss < 200 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "mission_bench: error: " << e.what() << '\n';
    return 2;
  }
}
