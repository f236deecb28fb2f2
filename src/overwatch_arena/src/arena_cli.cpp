#include "overwatch/arena/arena_cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "overwatch/arena/arena_bench.hpp"
#include "overwatch/arena/arena_generator.hpp"
#include "overwatch/arena/arena_preview.hpp"
#include "overwatch/mission/mission_runner.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace overwatch::arena {
namespace fs = std::filesystem;
namespace {

constexpr int kBadInput = 2;

struct GenerateArgs {
  int count = 0;
  std::uint64_t seed = 0;
  std::string out;
  std::string difficulty = "medium";
  int robots = kMinRobots;
};

struct BenchArgs {
  std::string dir;
  std::string seeds = "1-3";
  int jobs = 2;
  std::string out;           // default <dir>/bench
  std::string robot_config;  // default: the installed ATRV-Jr
  double max_sim_time_s = 900.0;
  bool quiet = false;
};

void MakeDir(const std::string& option, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw std::invalid_argument(option + ": " + dir + ": cannot create it");
}

int Generate(const GenerateArgs& a, std::ostream& out) {
  const auto difficulty = ParseDifficulty(a.difficulty);
  if (!difficulty) {
    throw std::invalid_argument("--difficulty: '" + a.difficulty + "' is not easy, medium or hard");
  }
  MakeDir("--out", a.out);
  for (int i = 0; i < a.count; ++i) {
    const GeneratedArena g = GenerateArena(a.seed, i, *difficulty, a.robots);
    const std::string stem = (fs::path(a.out) / g.name).string();
    std::ofstream(stem + ".yaml") << g.yaml;
    if (!fs::exists(stem + ".yaml")) throw std::invalid_argument("--out: " + stem + ".yaml: cannot write it");
    WritePreview(g.arena, stem + ".png");
  }
  out << "wrote " << a.count << " " << a.difficulty << " arenas of " << a.robots
      << " robots (generator seed " << a.seed
      << ") with previews to " << a.out << '\n';
  return 0;
}

std::vector<std::string> ArenaFiles(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::invalid_argument("DIR: " + dir + ": not a directory");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  if (files.empty()) throw std::invalid_argument("DIR: " + dir + ": no *.yaml arena in it");
  std::sort(files.begin(), files.end());
  return files;
}

// Failed runs again, with the map written: a run is deterministic, so this is the same run.
std::vector<std::string> FailurePictures(const std::vector<RunRecord>& records,
                                         const BenchOptions& options, const std::string& out_dir) {
  std::vector<std::string> pngs;
  for (const auto& r : records) {
    if (r.success) continue;
    const std::string dir = (fs::path(out_dir) / "failures" /
                             (r.arena + "_s" + std::to_string(r.seed))).string();
    try {
      const sim::Arena arena = sim::LoadArena(r.arena_file);
      mission::MissionOptions o = options.mission;
      o.write_frames = false;
      mission::MissionRunner runner(arena, o, r.seed, mission::DefaultControllerFactory(), dir);
      const auto result = runner.Run();
      if (!result.arena_map_png.empty()) pngs.push_back(result.arena_map_png);
    } catch (const std::exception& e) {
      std::cerr << "overwatch arena bench: no picture of " << r.arena << " seed " << r.seed << ": "
                << e.what() << '\n';
    }
  }
  return pngs;
}

int Bench(const BenchArgs& a, std::ostream& out, std::ostream& err) {
  BenchOptions options;
  options.seeds = ParseSeeds(a.seeds);
  options.jobs = a.jobs;
  options.mission.robots = robot::LoadRobotConfig(
      a.robot_config.empty() ? robot::DefaultRobotConfigPath() : a.robot_config);
  options.mission.max_sim_time_s = a.max_sim_time_s;
  options.mission.Validate();
  const auto files = ArenaFiles(a.dir);
  const std::string out_dir = a.out.empty() ? (fs::path(a.dir) / "bench").string() : a.out;
  MakeDir("--out", out_dir);
  const bool tty = isatty(STDERR_FILENO) == 1;
  double next_line_s = 0;
  const auto progress = [&](const BenchProgress& p) {
    if (a.quiet) return;
    const bool last = p.done == p.total;
    if (!tty && !last && p.elapsed_s < next_line_s) return;
    next_line_s = p.elapsed_s + 5.0;
    err << (tty ? "\r" : "") << BenchProgressLine(p.done, p.total, p.failed, p.elapsed_s)
        << (tty && !last ? "" : "\n") << std::flush;
  };
  const auto records = RunBench(files, options, progress);
  const BenchSummary summary = Summarise(records);
  WriteBenchFiles(out_dir, records, summary);
  const cv::Mat sheet = ContactSheet(FailurePictures(records, options, out_dir));
  cv::imwrite((fs::path(out_dir) / "failures.png").string(), sheet);
  char line[256];
  std::snprintf(line, sizeof line,
                "%d runs: success %.1f %%, bounds in cover %.1f %% (%d/%d), collisions %d, "
                "both-moving runs %d, long bounds %d, median time ratio %.2f",
                summary.runs, 100 * summary.success_rate, 100 * summary.in_cover_rate,
                summary.bounds_in_cover, summary.bounds_total, summary.collisions,
                summary.both_moving_runs, summary.long_bounds, summary.median_time_ratio);
  out << line << "\nresults: " << out_dir << "/{results.csv,summary.json,summary.md,failures.png}\n";
  return 0;
}

}  // namespace

std::vector<std::uint64_t> ParseSeeds(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--seeds: '" + text + "' " + why + " (e.g. 1-3, 7 or 1,5,9)");
  };
  std::vector<std::uint64_t> seeds;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string part = text.substr(pos, comma - pos);
    unsigned long long lo = 0;
    unsigned long long hi = 0;
    char dash = 0;
    char extra = 0;
    const int n = std::sscanf(part.c_str(), "%llu%c%llu%c", &lo, &dash, &hi, &extra);
    if (part.empty() || part[0] == '-' || part.find_first_not_of("0123456789-") != std::string::npos) {
      throw bad("is not a list of seeds");
    }
    if (n == 1) {
      hi = lo;
    } else if (n != 3 || dash != '-') {
      throw bad("is not a list of seeds");
    }
    if (hi < lo) throw bad("has an empty range");
    if (hi - lo >= 10000) throw bad("has a range of more than 10000 seeds");
    for (unsigned long long s = lo; s <= hi; ++s) seeds.push_back(s);
    pos = comma + 1;
  }
  return seeds;
}

std::string BenchProgressLine(int done, int total, int failed, double elapsed_s) {
  const double eta_s = done > 0 ? elapsed_s * (total - done) / done : 0.0;
  const auto mmss = [](double s) {
    char b[32];
    const long t = std::lround(s);
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
    return std::string(b);
  };
  char line[160];
  std::snprintf(line, sizeof line, "bench: %d/%d runs, %d failed, %s elapsed, ETA %s", done, total,
                failed, mmss(elapsed_s).c_str(), done > 0 ? mmss(eta_s).c_str() : "?");
  return line;
}

int RunArenaCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"overwatch arena: generated arenas and the benchmark on them", "overwatch arena"};
  app.require_subcommand(1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("overwatch arena: error: ") + e.what() + " (see --help)\n";
  });
  GenerateArgs g;
  CLI::App* gen = app.add_subcommand("generate", "write N seeded arenas with preview PNGs");
  gen->add_option("--count", g.count, "how many arenas")->required()->check(CLI::Range(1, 100000));
  gen->add_option("--seed", g.seed, "generator seed")->required();
  gen->add_option("--out", g.out, "directory to write them to")->required();
  gen->add_option("--difficulty", g.difficulty, "easy | medium | hard")->capture_default_str();
  gen->add_option("--robots", g.robots, "team size: r4, r5 and up to r6, r7, r8")
      ->check(CLI::Range(kMinRobots, kMaxRobots))
      ->capture_default_str();
  BenchArgs b;
  CLI::App* bench = app.add_subcommand("bench", "run every arena x seed and summarise");
  bench->add_option("DIR", b.dir, "directory of arena YAML files")->required();
  bench->add_option("--seeds", b.seeds, "mission seeds: 1-3, 7 or 1,5,9")->capture_default_str();
  bench->add_option("--jobs", b.jobs, "runs in parallel")->check(CLI::Range(1, 64))->capture_default_str();
  bench->add_option("--out", b.out, "output directory (default DIR/bench)");
  bench->add_option("--robot-config", b.robot_config, "every robot's calibration (default ATRV-Jr)");
  bench->add_option("--max-sim-time", b.max_sim_time_s, "seconds of sim time per run")
      ->check(CLI::Range(1e-3, 86400.0))->capture_default_str();
  bench->add_flag("--quiet", b.quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : kBadInput;
  }
  try {
    if (gen->parsed()) return Generate(g, out);
    return Bench(b, out, err);
  } catch (const std::exception& e) {  // options; arena/robot config errors name file and key
    err << "overwatch arena: error: " << e.what() << '\n';
  }
  return kBadInput;
}

}  // namespace overwatch::arena
