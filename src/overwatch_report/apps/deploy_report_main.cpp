// overwatch_deploy_report: the JSON report and track picture of one DDS deployment run, from
// the world's truth log and summary and each behavior node's log (deploy/launch_sim.sh runs it).
//   overwatch_deploy_report --arena FILE --seed N --truth-log FILE [--world-summary FILE]
//       --behavior-log ROBOT=FILE... [--vendors r4=fastdds,r5=cyclonedds]
//       [--network FILE.json] --report FILE [--out-dir DIR] [--log-level L]
// The result's summary goes to stdout; diagnostics through overwatch_log as node
// "deploy_report"; bad input is one line "overwatch_deploy_report: ..." on stderr, exit code 2.
// Exit codes: 0 mission succeeded, 1 mission failed, 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/nodes/cli_exit.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/dds/qos_file.hpp"
#include "overwatch/mission/mission_pictures.hpp"
#include "overwatch/mission/mission_report.hpp"
#include "overwatch/report/deploy_report.hpp"

namespace {

namespace nr = overwatch::nodes::report;  // the logs
namespace rp = overwatch::report;

struct Args {
  std::string arena, truth_log, world_summary, report, out_dir, vendors, network, log_level;
  std::uint64_t seed = 1;
  std::vector<std::string> behavior_logs;
  double endpoint_radius_m = 1.5;
};

// "a=x,b=y" or repeated "a=x" -> {a: x, b: y}; throws std::invalid_argument naming the item.
std::map<std::string, std::string> Pairs(const std::vector<std::string>& items,
                                         const std::string& what) {
  std::map<std::string, std::string> out;
  for (const std::string& item : items) {
    std::stringstream in(item);
    std::string pair;
    while (std::getline(in, pair, ',')) {
      const auto eq = pair.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) {
        throw std::invalid_argument(what + " '" + pair + "': expected ROBOT=VALUE");
      }
      out[pair.substr(0, eq)] = pair.substr(eq + 1);
    }
  }
  return out;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not JSON: " + e.what());
  }
}

// The run's network (docs/network.md): loopback, or the lab's links as asked and as applied,
// written by launch_sim.sh; kept in the report as `network`, as is.
void AddNetworkBlock(nlohmann::json& report, const std::string& network_file) {
  if (!network_file.empty()) report["network"] = ReadJson(network_file);
}

// The QoS of the run's nodes (docs/dds.md): every named profile after OVERWATCH_QOS_FILE, which
// launch_sim passes to every node and to this report; a key the file leaves out is the code's
// (and the nodes' options') value. Kept in the report as `deployment.qos`.
void AddQosBlock(nlohmann::json& report) {
  const overwatch::dds::QosFile file = overwatch::dds::QosFile::FromEnvironment();
  nlohmann::json qos{{"file", file.empty() ? nlohmann::json(nullptr) : nlohmann::json(file.path().string())}};
  for (const overwatch::dds::QosProfile& p : overwatch::dds::NamedProfiles()) {
    for (const auto& [key, value] : overwatch::dds::QosKeyValues(file.Apply(p))) {
      qos["profiles"][p.name][key] = value;
    }
  }
  report["deployment"]["qos"] = qos;
}

int Run(const Args& args) {
  const overwatch::sim::Arena arena = overwatch::sim::LoadTeamArena(args.arena);
  rp::DeployRun run;
  run.arena = &arena;
  run.seed = args.seed;
  // The radius the behaviors were briefed with, and judged by: a pair's, grown for a team.
  run.options.endpoint_radius_m =
      overwatch::behavior::TeamEndpointRadius(args.endpoint_radius_m, arena.robots.size());
  run.truth = nr::ReadTruthLog(args.truth_log);
  for (const auto& [robot, path] : Pairs(args.behavior_logs, "--behavior-log")) {
    run.behaviors[robot] = nr::ReadBehaviorLog(path);
  }
  nlohmann::json world = nlohmann::json::object();
  if (!args.world_summary.empty()) {
    world = ReadJson(args.world_summary);
    run.wall_time_s = world.value("wall_time_s", 0.0);
  }
  rp::DeployOutcome outcome = rp::Replay(run);
  if (!args.out_dir.empty()) {
    overwatch::mission::MissionPictures pictures(args.out_dir, arena, false);
    outcome.result.arena_map_png = pictures.WriteArenaMap(*outcome.metrics, run.options.endpoint_radius_m);
  }
  const auto vendors = Pairs(args.vendors.empty() ? std::vector<std::string>{}
                                                  : std::vector<std::string>{args.vendors},
                             "--vendors");
  nlohmann::json report = rp::DeployReportJson(run, outcome, vendors, {{"world", world}});
  AddNetworkBlock(report, args.network);
  AddQosBlock(report);
  overwatch::mission::WriteReport(args.report, report);
  spdlog::info("wrote {}{}", args.report,
               outcome.result.arena_map_png.empty() ? "" : " and " + outcome.result.arena_map_png);
  const auto& r = outcome.result;
  std::cout << "overwatch_deploy_report: " << (r.success ? "SUCCESS" : "FAILED") << " on "
            << r.arena << " seed " << r.seed << ": sim " << r.sim_time_s << " s, wall "
            << r.wall_time_s << " s, both_moving_s " << r.both_moving_s << ", max_movers "
            << r.max_movers << ", messages "
            << r.messages.sent << " sent / " << r.messages.received << " received\n";
  for (const auto& f : r.failures) std::cout << "  failure: " << f.detail << '\n';
  return r.success ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app{"overwatch_deploy_report: report of a DDS deployment run"};
  app.add_option("--arena", args.arena, "arena YAML file")->required();
  app.add_option("--seed", args.seed, "the run's seed");
  app.add_option("--truth-log", args.truth_log, "the world's truth CSV")->required();
  app.add_option("--world-summary", args.world_summary, "the world's JSON summary");
  app.add_option("--behavior-log", args.behavior_logs, "ROBOT=FILE, one per robot")->required();
  app.add_option("--vendors", args.vendors, "ROBOT=VENDOR,... (shown in the report)");
  app.add_option("--network", args.network, "the run's network block (JSON, from launch_sim)");
  app.add_option("--report", args.report, "JSON report to write")->required();
  app.add_option("--out-dir", args.out_dir, "where arena.png goes");
  app.add_option("--endpoint-radius", args.endpoint_radius_m,
                 "a pair's endpoint radius, metres (a team of N: 0.3 m more per robot over 2)")
      ->check(CLI::Range(0.01, 20.0));
  overwatch::log::AddLogLevelOption(app, args.log_level);
  try {
    app.parse(argc, argv);
    overwatch::log::Init("deploy_report", args.log_level);
  } catch (const CLI::ParseError& e) {
    return overwatch::nodes::apps::ExitOnParseError(app, e, "overwatch_deploy_report");
  } catch (const std::invalid_argument& e) {  // --log-level or OVERWATCH_LOG_LEVEL
    std::cerr << "overwatch_deploy_report: " << e.what() << '\n';
    return 2;
  }
  try {
    return Run(args);
  } catch (const std::exception& e) {
    std::cerr << "overwatch_deploy_report: " << e.what() << '\n';
    return 2;
  }
}
