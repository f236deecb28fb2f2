// overwatch_map_server: the shared obstacle map of up to five robots (ARL-MR-589 2.2).
//   overwatch_map_server --robots r4,r5 [--domain N] [--png FILE.png] [--png-period S]
//                        [--publish-period S] [--extent X0,Y0,X1,Y1] [--resolution M]
//                        [--robot-config FILE] [--log-level L]
// The robots' sonar ring and LADAR mount come from their robot config (default: the installed
// ATRV-Jr).
// Logs through overwatch_log as node "map_server" (--log-level, else OVERWATCH_LOG_LEVEL); bad
// input is one line "overwatch_map_server: ..." on stderr and exit code 2.
// Publishes rt/map (every --publish-period while it has a reader, and at exit); fuses the
// robots' cover sightings (rt/map/cover) and publishes the segments on rt/map/cover_segments
// (when new, at most every --publish-period), drawn on the PNG; writes the PNG every
// --png-period and once more on SIGINT/SIGTERM.
// Exit codes: 0 stopped by signal, 1 runtime failure, 2 bad input or setup failure.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "overwatch/nodes/cli_exit.hpp"
#include "overwatch/core/map/map_snapshot.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/nodes/map/map_server_node.hpp"
#include "overwatch/nodes/util/cpu_usage.hpp"
#include "overwatch/nodes/util/shutdown_signal.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/util/config_error.hpp"

namespace {

namespace nodes = overwatch::nodes;

struct Args {
  std::vector<std::string> robots;
  int domain = 0;
  std::string png;
  double png_period_s = 10;
  double publish_period_s = 1;
  std::vector<double> extent{-5, -5, 25, 25};
  double resolution_m = 0.05;
  std::string robot_config = overwatch::robot::DefaultRobotConfigPath();
};

std::chrono::milliseconds Millis(double s) {
  return std::chrono::milliseconds(static_cast<long>(std::lround(s * 1000)));
}

std::string Joined(const std::vector<double>& values) {
  std::ostringstream out;
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
  return out.str();
}

// The snapshot's directory must exist and be writable at start, not at the first snapshot.
void CheckPngPath(const std::string& png) {
  if (png.empty()) return;
  std::filesystem::path dir = std::filesystem::path(png).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec) || access(dir.c_str(), W_OK) != 0) {
    throw std::invalid_argument("--png '" + png + "': directory '" + dir.string() +
                                "' does not exist or is not writable");
  }
}

nodes::MapServerOptions ToOptions(const Args& a) {
  if (a.extent.size() != 4 || !(a.extent[2] > a.extent[0]) || !(a.extent[3] > a.extent[1])) {
    throw std::invalid_argument("--extent '" + Joined(a.extent) +
                                "': expected X0,Y0,X1,Y1 with X1 > X0 and Y1 > Y0");
  }
  if (!(a.png_period_s > 0) || !(a.publish_period_s > 0)) {
    throw std::invalid_argument("--png-period " + std::to_string(a.png_period_s) +
                                ", --publish-period " + std::to_string(a.publish_period_s) +
                                ": both must be > 0");
  }
  CheckPngPath(a.png);
  nodes::MapServerOptions o;
  o.robots = a.robots;
  o.map.grid.resolution_m = a.resolution_m;
  o.map.grid.origin_x_m = a.extent[0];
  o.map.grid.origin_y_m = a.extent[1];
  o.map.grid.width_cells = static_cast<int>(std::ceil((a.extent[2] - a.extent[0]) / a.resolution_m));
  o.map.grid.height_cells = static_cast<int>(std::ceil((a.extent[3] - a.extent[1]) / a.resolution_m));
  // Every robot of the map is of the --robot-config model (one config for all, for now).
  const overwatch::robot::RobotConfig robot = overwatch::robot::LoadRobotConfig(a.robot_config);
  o.map.sonar = overwatch::map::SonarModel::Of(robot.sonar);
  o.map.ladar_mount = {robot.ladar.mount_forward_m, 0, 0};
  o.png_path = a.png;
  o.png_period = Millis(a.png_period_s);
  o.publish_period = Millis(a.publish_period_s);
  o.Validate();
  return o;
}

int Run(const nodes::MapServerOptions& options, int domain, nodes::ShutdownSignal& shutdown) {
  const overwatch::dds::Participant participant(
      overwatch::dds::ParticipantOptions::FromEnvironment(domain, "map_server"));
  nodes::MapServerNode node(participant, options);
  spdlog::info("{} robots on {}, domain {}", options.robots.size(),
               to_string(participant.vendor()), domain);
  while (!shutdown.Wait(std::chrono::milliseconds(0))) node.Spin(std::chrono::milliseconds(20));
  node.PublishGrid();
  node.WriteSnapshot();
  for (const auto& [what, n] : node.counts().outcomes) {
    spdlog::info("{}: {}", what, n);
  }
  if (!options.png_path.empty()) spdlog::info("wrote {}", options.png_path);
  spdlog::info("stopped; {}", nodes::CpuUsageFields());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  nodes::ShutdownSignal shutdown;  // first: before DDS starts its threads
  Args args;
  CLI::App app{"overwatch_map_server: the robots' shared occupancy grid"};
  app.add_option("--robots", args.robots, "robot names, e.g. r4,r5")->required()->delimiter(',');
  app.add_option("--domain", args.domain, "DDS domain id")
      ->check(CLI::Range(0, overwatch::dds::kMaxDomainId));
  app.add_option("--png", args.png, "snapshot PNG path");
  app.add_option("--png-period", args.png_period_s, "wall seconds between snapshots");
  app.add_option("--publish-period", args.publish_period_s, "wall seconds between rt/map samples");
  app.add_option("--extent", args.extent, "X0,Y0,X1,Y1 in metres")->delimiter(',');
  app.add_option("--resolution", args.resolution_m, "metres per cell");
  app.add_option("--robot-config", args.robot_config,
                 "the robots' calibration (sonar ring, LADAR mount), YAML")
      ->capture_default_str();
  std::string log_level;  // empty: OVERWATCH_LOG_LEVEL, else info
  overwatch::log::AddLogLevelOption(app, log_level);
  nodes::MapServerOptions options;
  try {
    app.parse(argc, argv);
    options = ToOptions(args);
    overwatch::log::Init("map_server", log_level);
  } catch (const CLI::ParseError& e) {
    return overwatch::nodes::apps::ExitOnParseError(app, e, "overwatch_map_server");
  } catch (const std::invalid_argument& e) {
    std::cerr << "overwatch_map_server: " << e.what() << '\n';
    return 2;
  } catch (const overwatch::util::ConfigError& e) {  // the robot config: file, key, value
    std::cerr << "overwatch_map_server: " << e.what() << '\n';
    return 2;
  }
  try {
    return Run(options, args.domain, shutdown);
  } catch (const overwatch::map::SnapshotWriteError& e) {  // at run time: logged
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "overwatch_map_server: " << e.what() << '\n';
    return 2;
  }
}
