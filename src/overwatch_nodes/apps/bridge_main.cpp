// overwatch_bridge: one robot (the robot::Robot its --backend gives) on its DDS topics.
//   overwatch_bridge --robot r4 [--backend sim] [--world-socket PATH] [--domain N]
//                    [--robot-config FILE] [--clock sim|wall] [--sonar-hz X] [--odometry-hz X]
//                    [--camera-hz X] [--ladar-hz X] [--command-deadline S] [--log-level L]
// --robot-config: the robot's calibration (default: the installed ATRV-Jr).
// Logs through overwatch_log as node "<robot>/bridge" (--log-level, else OVERWATCH_LOG_LEVEL);
// bad input is one line "overwatch_bridge: ..." on stderr and exit code 2.
// Vendor: OVERWATCH_DDS (fastdds | cyclonedds), config: OVERWATCH_DDS_CONFIG (default: the
// shipped loopback-only file). Runs until SIGINT/SIGTERM or until the robot is lost.
// Exit codes: 0 stopped by signal, 1 robot lost, 2 bad input or setup failure.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <iostream>

#include "overwatch/nodes/cli_exit.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/nodes/backend/backend_factory.hpp"
#include "overwatch/nodes/bridge/bridge_node.hpp"
#include "overwatch/nodes/util/cpu_usage.hpp"
#include "overwatch/nodes/util/shutdown_signal.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace {

namespace nodes = overwatch::nodes;

struct Args {
  std::string backend = "sim";
  std::string clock = "sim";
  std::string log_level;  // empty: OVERWATCH_LOG_LEVEL, else info
  int domain = 0;
  std::string robot_config = overwatch::robot::DefaultRobotConfigPath();
  overwatch::robot::RobotConfig config;  // loaded from robot_config at parse time
  nodes::BackendOptions backend_options;
  nodes::BridgeOptions bridge;
};

int Serve(const Args& args, nodes::ShutdownSignal& shutdown) {
  // DDS first: a bad vendor or config fails before the backend connects to the robot.
  const overwatch::dds::Participant participant(overwatch::dds::ParticipantOptions::FromEnvironment(
      args.domain, args.backend_options.robot + "/bridge"));
  std::unique_ptr<overwatch::robot::Robot> backend = nodes::MakeRobot(args.backend_options);
  nodes::BridgeNode node(participant, *backend, args.config, args.bridge);
  spdlog::info("{} on {}, domain {}, backend {}, clock {}", backend->name(),
               to_string(participant.vendor()), args.domain, args.backend,
               to_string(args.bridge.clock));
  try {
    // Sleeps until the clock, a command, the watchdog or the signal: no polling period.
    while (!node.Spin(std::chrono::milliseconds(200), shutdown.fd())) {
    }
    shutdown.Wait(std::chrono::milliseconds(0));
  } catch (const overwatch::robot::RobotError& e) {
    spdlog::error("{} lost: {}; {}", args.backend_options.robot, e.what(),
                  nodes::CpuUsageFields());
    return 1;
  }
  try {
    backend->Stop();
  } catch (const overwatch::robot::RobotError& e) {  // e.g. the world was stopped first (Ctrl-C)
    spdlog::warn("{}: could not stop the base: {}", args.backend_options.robot, e.what());
  }
  spdlog::info("{} stopped (watchdog stops: {}, frames left {} right {}); {}", backend->name(),
               node.watchdog().stops(), node.frames(0), node.frames(1), nodes::CpuUsageFields());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  nodes::ShutdownSignal shutdown;  // first: before DDS starts its threads
  Args args;
  CLI::App app{"overwatch_bridge: a robot's servers on DDS"};
  app.add_option("--robot", args.backend_options.robot, "robot name, e.g. r4")->required();
  app.add_option("--backend", args.backend, "robot backend: sim");
  app.add_option("--world-socket", args.backend_options.world_socket,
                 "sim backend: the world's socket for this robot (default "
                 "/tmp/overwatch_world/<robot>.sock)");
  app.add_option("--domain", args.domain, "DDS domain id")
      ->check(CLI::Range(0, overwatch::dds::kMaxDomainId));
  app.add_option("--robot-config", args.robot_config, "the robot's calibration, YAML")
      ->capture_default_str();
  app.add_option("--clock", args.clock, "sim (rt/clock) or wall")
      ->check(CLI::IsMember({"sim", "wall"}));
  app.add_option("--sonar-hz", args.bridge.sonar_hz);
  app.add_option("--odometry-hz", args.bridge.odometry_hz);
  app.add_option("--camera-hz", args.bridge.camera_hz);
  app.add_option("--ladar-hz", args.bridge.ladar_hz);
  app.add_option("--command-deadline", args.bridge.command_deadline_s, "seconds of wall time");
  overwatch::log::AddLogLevelOption(app, args.log_level);
  try {
    app.parse(argc, argv);
    args.backend_options.kind = nodes::ParseBackendKind(args.backend);
    args.bridge.clock = args.clock == "wall" ? nodes::ClockSource::kWall : nodes::ClockSource::kSim;
    if (args.backend_options.world_socket.empty()) {
      args.backend_options.world_socket =
          "/tmp/overwatch_world/" + args.backend_options.robot + ".sock";
    }
    args.backend_options.Validate();
    args.bridge.Validate();
    args.config = overwatch::robot::LoadRobotConfig(args.robot_config);
    overwatch::log::Init(args.backend_options.robot + "/bridge", args.log_level);
  } catch (const CLI::ParseError& e) {
    return overwatch::nodes::apps::ExitOnParseError(app, e, "overwatch_bridge");
  } catch (const std::invalid_argument& e) {
    std::cerr << "overwatch_bridge: " << e.what() << '\n';
    return 2;
  } catch (const overwatch::util::ConfigError& e) {  // the robot config: file, key, value
    std::cerr << "overwatch_bridge: " << e.what() << '\n';
    return 2;
  }
  try {
    return Serve(args, shutdown);
  } catch (const std::exception& e) {  // backend unreachable, DDS setup (vendor, config)
    std::cerr << "overwatch_bridge: " << e.what() << '\n';
    return 2;
  }
}
