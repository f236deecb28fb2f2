// overwatch_world: hosts the shared simulated world for the DDS deployment.
//   overwatch_world --arena FILE [--seed N] [--rtf X] [--clock-period S] [--socket-dir DIR]
//                   [--truth-log FILE]
//                   [--summary FILE] [--max-sim-time S] [--no-wait] [--domain N]
//                   [--robot-config FILE] [--log-level L]
//   overwatch_world --arena FILE --list-robots | --print-extent | --print-beacon-facing
//                   | --print-beacon-side-room [--endpoint-radius R]
//                   [--wait-readers N] [--start-timeout S]
// Serves each robot's bridge on <socket-dir>/<robot>.sock, publishes rt/clock, and runs until
// SIGINT/SIGTERM (or --max-sim-time). Sim time is held at 0 until every robot's bridge is
// connected and rt/clock has --wait-readers readers (unless --no-wait); if that takes more than
// --start-timeout wall seconds (default 0: forever; launch_sim passes 120), it exits 1 naming
// what is missing. Every robot is built from --robot-config (default: the installed ATRV-Jr).
// Logs through overwatch_log as node "world" (--log-level, else OVERWATCH_LOG_LEVEL); bad input
// is one line "overwatch_world: ..." on stderr and exit code 2.
// Exit codes: 0 clean stop, 1 runtime failure, 2 bad input or setup failure.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/nodes/cli_exit.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/nodes/report/truth_log.hpp"
#include "overwatch/nodes/util/cpu_usage.hpp"
#include "overwatch/nodes/util/shutdown_signal.hpp"
#include "overwatch/nodes/world/world_loop.hpp"
#include "overwatch/nodes/world/world_server.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/beacon_room.hpp"
#include "overwatch/sim/world.hpp"
#include "overwatch/util/config_error.hpp"

namespace {

namespace nw = overwatch::nodes::world;

struct Args {
  std::string arena;
  std::uint64_t seed = 1;
  std::string socket_dir = "/tmp/overwatch_world";
  std::string truth_log;
  std::string summary;
  bool no_wait = false;
  bool list_robots = false;
  bool print_extent = false;
  bool print_beacon_facing = false;
  bool print_beacon_side_room = false;
  // A pair's endpoint radius (the behavior node's --endpoint-radius), for the side room only.
  double endpoint_radius_m = overwatch::behavior::BehaviorOptions{}.endpoint_radius_m;
  int domain = 0;
  int wait_readers = 0;
  double start_timeout_s = 0;  // wall seconds the start gate may stay shut; 0: forever
  std::string log_level;  // empty: OVERWATCH_LOG_LEVEL, else info
  std::string robot_config = overwatch::robot::DefaultRobotConfigPath();
  // rt/clock every 50 ms of sim time: the behavior's 20 Hz ticks and every default sensor rate
  // of the bridge (20, 10, 5 Hz) fall on its multiples, so they happen at the sim times they
  // would with a sample every step, for a fifth of the clock traffic; and at least every
  // 100 ms of wall time at a low rtf (the nodes' clock-stale rules are 500 ms of wall time).
  nw::WorldLoopOptions loop = [] {
    nw::WorldLoopOptions o;
    o.clock_period_s = 0.05;
    o.clock_max_gap_s = 0.1;
    return o;
  }();
};

void WriteSummary(const std::string& path, const Args& args, const nw::WorldRunSummary& s) {
  const overwatch::nodes::CpuUsage cpu = overwatch::nodes::ProcessCpuUsage();
  nlohmann::json j = {{"arena", args.arena},           {"seed", args.seed},
                      {"rtf_target", args.loop.pacer.rtf}, {"sim_time_s", s.sim_time_s},
                      {"wall_time_s", s.wall_time_s},  {"lost_s", s.lost_s},
                      {"bridge_disconnects", s.bridge_disconnects},
                      {"reached_max_sim_time", s.reached_max_sim_time},
                      {"cpu_s", cpu.total_s()}, {"peak_rss_mib", cpu.peak_rss_mib}};
  std::ofstream(path) << j.dump(2) << '\n';
}

int Run(const Args& args, overwatch::nodes::ShutdownSignal& shutdown) {
  const overwatch::sim::Arena arena = overwatch::sim::LoadTeamArena(args.arena);
  // LoadTeamArena enforces the team rules (2 to 5 robots, names): the deployment's one arena
  // reader, so that launch_sim (through --list-robots) and a hand launch both stop at once.
  const overwatch::robot::RobotConfig robot = overwatch::robot::LoadRobotConfig(args.robot_config);
  if (args.list_robots) {
    for (std::size_t i = 0; i < arena.robots.size(); ++i) {
      std::cout << (i ? " " : "") << arena.robots[i].name;
    }
    std::cout << '\n';
    return 0;
  }
  if (args.print_beacon_facing) {  // the behaviors' briefing: their END slots are anchored on it
    std::cout << arena.endpoint.facing_rad * 180.0 / M_PI << '\n';
    return 0;
  }
  if (args.print_beacon_side_room) {
    // The behaviors' briefing with the facing (behavior --beacon-side-room-m): the free wall
    // either side of the beacon over the team's end zone, as `overwatch mission` measures it
    // (sim/beacon_room.hpp). Shortest round-trip decimals, "inf" for no limit.
    const double radius_m =
        overwatch::behavior::TeamEndpointRadius(args.endpoint_radius_m, arena.robots.size());
    const overwatch::sim::BeaconSideRoom room = overwatch::sim::MeasureBeaconSideRoom(
        arena, overwatch::behavior::EndZoneDepth(radius_m, robot.base.radius_m));
    fmt::print("{},{}\n", room.ccw_m, room.cw_m);
    return 0;
  }
  if (args.print_extent) {  // the room with a 1 m margin, for the map server's --extent
    std::cout << -1.0 << ',' << -1.0 << ',' << arena.size.x() + 1.0 << ',' << arena.size.y() + 1.0
              << '\n';
    return 0;
  }
  // DDS first: a bad vendor or config fails before any socket or log file is created.
  const overwatch::dds::Participant participant(
      overwatch::dds::ParticipantOptions::FromEnvironment(args.domain, "world"));
  overwatch::dds::Writer<overwatch::msgs::Clock> clock(
      participant, std::string(overwatch::dds::topics::kClock),
      overwatch::dds::QosProfile::Clock());
  overwatch::sim::World world(arena, overwatch::sim::SimOptions{}, robot, args.seed);
  nw::WorldServer server(world, args.socket_dir);
  std::optional<overwatch::nodes::report::TruthLogWriter> truth;
  if (!args.truth_log.empty()) truth.emplace(args.truth_log);

  nw::WorldLoopHooks hooks;
  hooks.clock = [&](std::int64_t t) { clock.Write(overwatch::dds::ToClock(t)); };
  if (!args.no_wait) {
    // A node that never comes (a refused secure handshake, a bridge that died at start) must
    // not hold the run forever: past --start-timeout the world ends with one line saying who
    // is missing (exit 1), and the launcher stops the rest.
    const auto gate_opened = std::chrono::steady_clock::now();
    hooks.ready = [&, gate_opened] {
      const int matched = clock.events().counts().matched;
      if (server.all_connected() && matched >= args.wait_readers) return true;
      const double waited_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - gate_opened).count();
      if (args.start_timeout_s > 0 && waited_s > args.start_timeout_s) {
        std::string missing;
        for (const std::string& name : world.robot_names()) {
          if (!server.connected(name)) missing += (missing.empty() ? "" : ",") + name;
        }
        throw std::runtime_error(fmt::format(
            "not started after {:g} s (--start-timeout): bridges not connected: {}; rt/clock has "
            "{} of {} readers",
            args.start_timeout_s, missing.empty() ? "none" : missing, matched, args.wait_readers));
      }
      return false;
    };
  }
  hooks.truth = [&](double t, const std::string& robot, const overwatch::sim::GroundTruth& g) {
    if (truth) truth->Add({t, robot, {g.pose, g.velocity, g.distance_m, g.collisions}});
  };
  hooks.progress = [](const std::string& line) { spdlog::info("{}", line); };
  spdlog::info("arena {}, seed {}, sockets in {}{}", arena.name, args.seed, args.socket_dir,
               args.no_wait ? "" : ", waiting for every bridge");

  nw::WorldLoop loop(world, server, args.loop, hooks);
  const nw::WorldRunSummary summary = loop.Run(shutdown.fd());
  if (truth) truth->Flush();
  if (!args.summary.empty()) WriteSummary(args.summary, args, summary);
  spdlog::info("stopped at sim {} s after {} s wall; {}", summary.sim_time_s,
               summary.wall_time_s, overwatch::nodes::CpuUsageFields());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  overwatch::nodes::ShutdownSignal shutdown;  // first: before any thread exists
  Args args;
  CLI::App app{"overwatch_world: the shared simulated world of the DDS deployment"};
  app.add_option("--arena", args.arena, "arena YAML file")->required();
  app.add_option("--seed", args.seed, "simulator seed");
  app.add_option("--rtf", args.loop.pacer.rtf, "target real-time factor, (0, 1000]");
  app.add_option("--step", args.loop.pacer.step_s, "physics step, sim seconds");
  app.add_option("--clock-period", args.loop.clock_period_s,
                 "sim seconds between rt/clock samples, rounded up to whole steps")
      ->capture_default_str();
  app.add_option("--socket-dir", args.socket_dir, "directory of the per-robot bridge sockets");
  app.add_option("--robot-config", args.robot_config, "every robot's calibration, YAML")
      ->capture_default_str();
  app.add_option("--truth-log", args.truth_log, "write the ground-truth track (CSV) here");
  app.add_option("--summary", args.summary, "write a JSON run summary here on exit");
  app.add_option("--max-sim-time", args.loop.max_sim_time_s, "stop at this sim time (0: never)");
  app.add_flag("--no-wait", args.no_wait, "start sim time without waiting for the bridges");
  app.add_flag("--list-robots", args.list_robots, "print the arena's robot names and exit");
  app.add_flag("--print-extent", args.print_extent,
               "print the room with a 1 m margin as X0,Y0,X1,Y1 and exit");
  app.add_flag("--print-beacon-facing", args.print_beacon_facing,
               "print the compass direction the beacon faces, degrees, and exit");
  app.add_flag("--print-beacon-side-room", args.print_beacon_side_room,
               "print the free wall either side of the beacon as CCW,CW metres and exit");
  app.add_option("--endpoint-radius", args.endpoint_radius_m,
                 "with --print-beacon-side-room: a pair's endpoint radius, metres")
      ->check(CLI::Range(0.5, 10.0))
      ->capture_default_str();
  app.add_option("--domain", args.domain, "DDS domain id")
      ->check(CLI::Range(0, overwatch::dds::kMaxDomainId));
  app.add_option("--wait-readers", args.wait_readers,
                 "also hold sim time until rt/clock has this many readers")
      ->check(CLI::Range(0, 100));
  app.add_option("--start-timeout", args.start_timeout_s,
                 "wall seconds to wait for every bridge and clock reader before giving up "
                 "(exit 1); 0: wait forever")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  overwatch::log::AddLogLevelOption(app, args.log_level);
  try {
    app.parse(argc, argv);
    args.loop.Validate();
    overwatch::log::Init("world", args.log_level);
  } catch (const CLI::ParseError& e) {
    return overwatch::nodes::apps::ExitOnParseError(app, e, "overwatch_world");
  } catch (const std::invalid_argument& e) {
    std::cerr << "overwatch_world: " << e.what() << '\n';
    return 2;
  }
  try {
    return Run(args, shutdown);
  } catch (const overwatch::util::ConfigError& e) {  // arena or robot config: file, key, value
    std::cerr << "overwatch_world: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "overwatch_world: " << args.arena << ": " << e.what() << '\n';
    return 2;
  } catch (const overwatch::dds::DdsError& e) {
    std::cerr << "overwatch_world: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {  // at run time: logged
    spdlog::error("{}", e.what());
    return 1;
  }
}
