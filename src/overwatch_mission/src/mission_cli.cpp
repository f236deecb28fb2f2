#include "overwatch/mission/mission_cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "overwatch/log/log.hpp"
#include "overwatch/mission/mission_report.hpp"
#include "overwatch/mission/mission_runner.hpp"
#include "overwatch/mission/progress_printer.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::mission {
namespace {

constexpr const char* kPrefix = "overwatch mission: error: ";

void AddRateOptions(CLI::App& cmd, TickRates& rates) {
  cmd.add_option("--physics-hz", rates.physics_hz, "physics rate")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  cmd.add_option("--behavior-hz", rates.behavior_hz, "behavior Step rate")
      ->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  cmd.add_option("--sonar-hz", rates.sonar_hz)->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  cmd.add_option("--odometry-hz", rates.odometry_hz, "compass and odometry rate")
      ->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  cmd.add_option("--camera-hz", rates.camera_hz, "rate of the frames the behavior asks for")
      ->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  cmd.add_option("--ladar-hz", rates.ladar_hz, "0: LADAR off")->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
}

void AddChannelOptions(CLI::App& cmd, MissionCliArgs& args) {
  auto& o = args.options;
  cmd.add_option("--msg-delay-ms", args.msg_delay_ms, "fixed latency of every message")
      ->check(CLI::Range(0.0, 60000.0))->capture_default_str();
  cmd.add_option("--msg-jitter-ms", args.msg_jitter_ms, "extra latency, uniform in [0, J]")
      ->check(CLI::Range(0.0, 60000.0))->capture_default_str();
  cmd.add_option("--msg-loss", o.channel.loss_probability, "probability that a message is lost")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd.add_option("--msg-seed", o.channel_seed, "seed of loss and jitter (default: from --seed)");
  cmd.add_option("--share-cover", args.share_cover,
                 "robots share cover sightings and choose cover from the team's (issue 12)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd.add_option("--drop-message", args.drop_messages,
                 "drop the K-th message published (1-based, all robots; repeatable)")
      ->check(CLI::PositiveNumber);
}

// "WxH" -> camera size; throws std::invalid_argument naming the option. Empty: unchanged.
void ApplyCameraSize(const std::string& text, robot::CameraConfig& camera) {
  if (text.empty()) return;
  int w = 0;
  int h = 0;
  char x = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x') {
    throw std::invalid_argument("--camera-size: '" + text + "' is not WIDTHxHEIGHT, e.g. 320x240");
  }
  camera.width_px = w;
  camera.height_px = h;
}

std::string ReportPath(const MissionCliArgs& args) {
  if (!args.report.empty()) return args.report;
  if (args.out_dir.empty()) return {};
  return (std::filesystem::path(args.out_dir) / "report.json").string();
}

void CreateOutDir(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::invalid_argument("--out-dir: " + dir + ": cannot create it");
  }
}

// Rejects a report path whose directory does not exist before a long run, not after it.
void CheckReportPath(const std::string& path) {
  if (path.empty()) return;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw std::invalid_argument("--report: " + path + ": directory " + parent.string() +
                                " does not exist");
  }
}

void PrintSummary(const MissionResult& r, const std::string& report, std::ostream& out) {
  char line[160];
  std::snprintf(line, sizeof line, "mission %s on %s, seed %llu: %.1f s sim in %.2f s wall",
                r.success ? "SUCCEEDED" : "FAILED", r.arena.c_str(),
                static_cast<unsigned long long>(r.seed), r.sim_time_s, r.wall_time_s);
  out << line << '\n';
  for (const auto& f : r.failures) out << "  failure: " << f.detail << '\n';
  if (!report.empty()) out << "report: " << report << '\n';
  if (!r.arena_map_png.empty()) {
    const auto pngs = std::count_if(r.frame_files.begin(), r.frame_files.end(), [](const auto& f) {
      return std::filesystem::path(f).extension() == ".png";
    });
    out << "pictures: " << r.arena_map_png << " and " << pngs
        << " annotated camera frames (PNG, with PPM copies) in "
        << std::filesystem::path(r.arena_map_png).parent_path().string() << '\n';
  }
}

// Every robot's calibration: the --robot-config file (loaded and validated once), with
// --camera-size applied. Throws robot::RobotConfigError naming file, key and value.
robot::RobotConfig RobotConfigOf(const MissionCliArgs& args) {
  robot::RobotConfig config = robot::LoadRobotConfig(
      args.robot_config.empty() ? robot::DefaultRobotConfigPath() : args.robot_config);
  ApplyCameraSize(args.camera_size, config.camera);
  return config;
}

// The MissionOptions the command line describes; throws std::invalid_argument naming the option
// or field that is out of range, robot::RobotConfigError for a bad robot config.
MissionOptions ResolveOptions(const MissionCliArgs& args) {
  MissionOptions options = args.options;
  options.robots = RobotConfigOf(args);
  options.channel.delay_s = args.msg_delay_ms / 1000.0;
  options.channel.jitter_s = args.msg_jitter_ms / 1000.0;
  options.realtime_factor = args.realtime ? 1.0 : 0.0;
  options.write_frames = !args.no_frames;
  if (args.share_cover != "on" && args.share_cover != "off") {
    throw std::invalid_argument("--share-cover: '" + args.share_cover + "' is not on or off");
  }
  options.share_cover = args.share_cover == "on";
  options.Validate();
  return options;
}

void InstallDrops(MissionRunner& runner, const std::vector<std::uint64_t>& drop_messages) {
  if (drop_messages.empty()) return;
  const std::set<std::uint64_t> drops(drop_messages.begin(), drop_messages.end());
  runner.channel().SetDropPredicate(
      [drops](std::uint64_t k, const protocol::RobotMessage&) { return drops.count(k) > 0; });
}

// Runs, reports, summarises. A failure inside the run is a failed mission (1); a report that
// cannot be written is bad input (2), like a report directory that does not exist.
ExitCode Execute(MissionRunner& runner, const MissionOptions& options, const std::string& report,
                 std::ostream& out, std::ostream& err) {
  MissionResult result;
  try {
    result = runner.Run();
  } catch (const std::exception& e) {
    spdlog::error("the run failed: {}", e.what());
    return ExitCode::kMissionFailed;
  }
  try {
    if (!report.empty()) WriteReport(report, ReportJson(result, options));
  } catch (const std::exception& e) {
    err << kPrefix << e.what() << '\n';
    return ExitCode::kBadInput;
  }
  PrintSummary(result, report, out);
  return result.success ? ExitCode::kSuccess : ExitCode::kMissionFailed;
}

}  // namespace

CLI::App* AddMissionCommand(CLI::App& app, MissionCliArgs& args) {
  CLI::App* cmd = app.add_subcommand("mission", "run the two-robot mission in one process");
  cmd->add_option("--arena", args.arena, "arena YAML file")->required();
  cmd->add_option("--seed", args.seed, "seed of the simulator and the channel")->capture_default_str();
  cmd->add_option("--report", args.report, "JSON report (default <out-dir>/report.json)");
  cmd->add_option("--out-dir", args.out_dir, "directory for the pictures (and the report)");
  cmd->add_option("--max-sim-time", args.options.max_sim_time_s, "seconds of sim time")
      ->check(CLI::Range(1e-3, 86400.0))->capture_default_str();
  cmd->add_flag("--realtime", args.realtime, "pace the run to the wall clock");
  cmd->add_option("--endpoint-radius", args.options.endpoint_radius_m, "metres")
      ->check(CLI::Range(1e-3, 20.0))->capture_default_str();
  cmd->add_option("--robot-config", args.robot_config,
                  "every robot's calibration, YAML (default: the installed ATRV-Jr, " +
                      robot::DefaultRobotConfigPath() + ")");
  cmd->add_option("--camera-size", args.camera_size,
                  "WIDTHxHEIGHT: render at this size instead of the robot config's");
  cmd->add_flag("--no-frames", args.no_frames, "write only the arena map, no camera frames");
  cmd->add_flag("--quiet", args.quiet, "no progress line");
  log::AddLogLevelOption(*cmd, args.log_level);
  AddRateOptions(*cmd, args.options.rates);
  AddChannelOptions(*cmd, args);
  return cmd;
}

ExitCode RunMissionCommand(MissionCliArgs args, std::ostream& out, std::ostream& err) {
  std::unique_ptr<sim::Arena> arena;
  std::unique_ptr<MissionRunner> runner;
  const std::string report = ReportPath(args);
  try {
    log::Init("overwatch", args.log_level);  // throws std::invalid_argument for a bad level
    args.options = ResolveOptions(args);
    CreateOutDir(args.out_dir);
    CheckReportPath(report);
    arena = std::make_unique<sim::Arena>(sim::LoadTeamArena(args.arena));
    runner = std::make_unique<MissionRunner>(*arena, args.options, args.seed,
                                             DefaultControllerFactory(), args.out_dir);
  } catch (const util::ConfigError& e) {  // arena or robot config: names file and key
    err << kPrefix << e.what() << '\n';
    return ExitCode::kBadInput;
  } catch (const std::exception& e) {  // options, out dir, or an arena the World rejects
    err << kPrefix << (arena ? args.arena + ": " : std::string()) << e.what() << '\n';
    return ExitCode::kBadInput;
  }
  InstallDrops(*runner, args.drop_messages);
  if (!args.quiet) runner->SetProgress(ProgressPrinter(err, isatty(STDERR_FILENO) == 1));
  return Execute(*runner, args.options, report, out, err);
}

int RunOverwatch(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"overwatch: cooperative bounding overwatch (ARL-MR-589)", "overwatch"};
  app.require_subcommand(1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("overwatch: error: ") + e.what() + " (see --help)\n";
  });
  MissionCliArgs args;
  CLI::App* mission = AddMissionCommand(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : static_cast<int>(ExitCode::kBadInput);
  }
  if (mission->parsed()) return static_cast<int>(RunMissionCommand(args, out, err));
  return static_cast<int>(ExitCode::kBadInput);
}

}  // namespace overwatch::mission
