// overwatch_behavior: one robot's bounding-overwatch behavior (the same as `overwatch
// mission` runs) fed from DDS, on the sim clock from rt/clock.
//   overwatch_behavior --robot r4 --team r5[,r6...] [--domain N] [--log FILE.jsonl]
//                      [--robot-config FILE] [--max-sim-time S] [--linger S] [--use-ladar]
//                      [--lease-ms N] [--companion-timeout S] [--companion-silence S]
//                      [--beacon-facing-deg DEG [--beacon-side-room-m CCW,CW]]
//                      [--share-cover on|off] [--log-level L]
// --team: the other robots of the team (1 to 4 robot names, distinct, not --robot); one message
// reader each. --companion NAME is the same as --team NAME (a pair), kept for the pair's
// scripts and tests; give one of the two.
// --robot-config: this robot's calibration (default: the installed ATRV-Jr).
// --beacon-side-room-m: with the facing, the free wall either side of the beacon in metres
// ("inf": no limit), as `overwatch_world --print-beacon-side-room` prints it; keeps a team's END
// slots off a corner (docs/behavior.md).
// --share-cover: send this robot's cover sightings on rt/map/cover and use its teammates'
// (issue 12 §2); default off, as `overwatch mission --share-cover`.
// Logs through overwatch_log as node "<robot>/behavior" (--log-level, else OVERWATCH_LOG_LEVEL);
// bad input is one line "overwatch_behavior: ..." on stderr and exit code 2.
// Vendor: OVERWATCH_DDS, config: OVERWATCH_DDS_CONFIG.
// Exit codes: 0 mission done, 1 timed out, 2 bad input or setup failure, 3 every teammate lost
// (robot stopped), 4 clock lost (robot stopped), 5 stopped by SIGINT/SIGTERM.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "overwatch/nodes/cli_exit.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/nodes/behavior/behavior_node.hpp"
#include "overwatch/nodes/util/cpu_usage.hpp"
#include "overwatch/nodes/util/shutdown_signal.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace {

namespace nodes = overwatch::nodes;
using overwatch::nodes::report::EndReason;

struct Args {
  nodes::BehaviorNodeOptions behavior;
  nodes::BehaviorDdsOptions dds;
  int domain = 0;
  int lease_ms = 1000;
  std::string team;       // "r5,r6" as given
  std::string companion;  // --companion: a team of one
  std::string share_cover = "off";  // --share-cover on|off
  std::string side_room;  // --beacon-side-room-m CCW,CW as given
  std::string log;
  std::string log_level;  // empty: OVERWATCH_LOG_LEVEL, else info
  std::string robot_config = overwatch::robot::DefaultRobotConfigPath();
  overwatch::robot::RobotConfig config;  // loaded from robot_config at parse time
};

// "CCW,CW", each a number of metres or "inf"; the range is BehaviorNodeOptions::Validate's.
overwatch::behavior::SideRoom ParseSideRoom(const std::string& text) {
  const auto bad = [&text]() {
    return std::invalid_argument("--beacon-side-room-m: '" + text +
                                 "' is not CCW,CW (two lengths in metres, or inf)");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) throw bad();
  const auto length = [&bad](const std::string& s) {
    if (s == "inf") return std::numeric_limits<double>::infinity();
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      throw bad();
    }
    if (used != s.size() || !std::isfinite(v)) throw bad();
    return v;
  };
  return {length(text.substr(0, comma)), length(text.substr(comma + 1))};
}

int ExitCode(EndReason reason) {
  switch (reason) {
    case EndReason::kMissionDone: return 0;
    case EndReason::kTimedOut: return 1;
    case EndReason::kCompanionLost: return 3;
    case EndReason::kSensorsLost: return 4;
    case EndReason::kShutdown: return 5;
  }
  return 1;
}

// "r5,r6" -> {r5, r6}; empty items kept (Validate refuses them by name).
std::vector<std::string> SplitTeam(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream in(csv);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  if (!csv.empty() && csv.back() == ',') out.emplace_back();
  return out;
}

int Run(const Args& args, nodes::ShutdownSignal& shutdown) {
  nodes::BehaviorDriver driver(args.behavior,
                               nodes::MakeMissionController(args.behavior, args.config));
  // DDS first: a bad vendor or config fails before the log file is created.
  const overwatch::dds::Participant participant(overwatch::dds::ParticipantOptions::FromEnvironment(
      args.domain, args.behavior.robot + "/behavior"));
  std::optional<nodes::report::BehaviorLogWriter> log;
  if (!args.log.empty()) log.emplace(args.log);
  nodes::BehaviorNode node(participant, driver, log ? &*log : nullptr, args.dds);
  spdlog::info("{} (team {}) on {}, domain {}", args.behavior.robot, args.team,
               to_string(participant.vendor()), args.domain);
  std::optional<EndReason> end;
  while (!end) {
    if (shutdown.Wait(std::chrono::milliseconds(0))) {
      node.StopRobot();
      end = EndReason::kShutdown;
      if (log) log->End(node.now_s(), *end);
      break;
    }
    // Sleeps until the clock, the heartbeat or the signal: no polling period.
    end = node.Spin(args.dds.heartbeat, shutdown.fd());
  }
  spdlog::info("{} ended at t={} s: {} (teammates {}); {}; camera readers made {}/{}; {}",
               args.behavior.robot, node.now_s(), to_string(*end), driver.team().Summary(),
               node.CoverSummary(), node.camera_readers_made(0), node.camera_readers_made(1),
               nodes::CpuUsageFields());
  return ExitCode(*end);
}

}  // namespace

int main(int argc, char** argv) {
  nodes::ShutdownSignal shutdown;  // first: before DDS starts its threads
  Args args;
  CLI::App app{"overwatch_behavior: the bounding-overwatch behavior of one robot, over DDS"};
  app.add_option("--robot", args.behavior.robot, "this robot, e.g. r4")->required();
  auto* team = app.add_option("--team", args.team, "the teammates, e.g. r5,r6 (1 to 4)");
  app.add_option("--companion", args.companion, "the other robot of a pair: --team NAME")
      ->excludes(team);
  app.add_option("--domain", args.domain, "DDS domain id")
      ->check(CLI::Range(0, overwatch::dds::kMaxDomainId));
  app.add_option("--log", args.log, "write the behavior log (JSON lines) here");
  app.add_option("--robot-config", args.robot_config, "this robot's calibration, YAML")
      ->capture_default_str();
  app.add_option("--max-sim-time", args.behavior.max_sim_time_s, "give up at this sim time");
  app.add_option("--linger", args.behavior.linger_s, "sim seconds in END before ending");
  app.add_option("--companion-timeout", args.behavior.companion_timeout_s,
                 "sim seconds for each teammate to be seen at all, else it is lost")
      ->check(CLI::Range(1.0, 86400.0));
  app.add_option("--companion-silence", args.behavior.companion_silence_s,
                 "sim seconds without a message from a teammate before it is lost")
      ->check(CLI::Range(2.0, 3600.0));
  app.add_flag("--use-ladar", args.behavior.use_ladar, "feed LADAR scans to the behavior");
  app.add_option("--endpoint-radius", args.behavior.endpoint_radius_m,
                 "a pair's endpoint radius, metres (a team of N gets 0.3 m more per robot over 2)")
      ->check(CLI::Range(0.5, 10.0))
      ->capture_default_str();
  app.add_option("--beacon-facing-deg", args.behavior.beacon_facing_deg,
                 "compass direction the beacon faces, degrees (launch_sim takes it from the "
                 "arena); anchors a team's END slots")
      ->check(CLI::Range(-360.0, 360.0));
  app.add_option("--beacon-side-room-m", args.side_room,
                 "CCW,CW: the free wall either side of the beacon, metres or inf (launch_sim "
                 "takes it from the arena)");
  app.add_option("--lease-ms", args.lease_ms, "liveliness lease of the message lines, ms")
      ->check(CLI::Range(100, 60000));
  app.add_option("--share-cover", args.share_cover,
                 "on|off: share cover sightings with the team on rt/map/cover")
      ->capture_default_str();
  overwatch::log::AddLogLevelOption(app, args.log_level);
  try {
    app.parse(argc, argv);
    if (args.share_cover != "on" && args.share_cover != "off") {
      throw std::invalid_argument("--share-cover: '" + args.share_cover + "' is not on or off");
    }
    args.behavior.share_cover = args.share_cover == "on";
    if (!args.side_room.empty()) args.behavior.beacon_side_room = ParseSideRoom(args.side_room);
    if (args.team.empty() && args.companion.empty()) {
      throw std::invalid_argument("--team: required (or --companion NAME for a pair)");
    }
    if (!args.companion.empty()) args.team = args.companion;
    args.behavior.team = SplitTeam(args.team);
    args.behavior.Validate();
    args.dds.liveliness_lease = std::chrono::milliseconds(args.lease_ms);
    args.config = overwatch::robot::LoadRobotConfig(args.robot_config);
    overwatch::log::Init(args.behavior.robot + "/behavior", args.log_level);
  } catch (const CLI::ParseError& e) {
    return overwatch::nodes::apps::ExitOnParseError(app, e, "overwatch_behavior");
  } catch (const std::invalid_argument& e) {
    std::cerr << "overwatch_behavior: " << e.what() << '\n';
    return 2;
  } catch (const overwatch::util::ConfigError& e) {  // the robot config: file, key, value
    std::cerr << "overwatch_behavior: " << e.what() << '\n';
    return 2;
  }
  try {
    return Run(args, shutdown);
  } catch (const std::exception& e) {  // DDS setup (vendor, config), log file, bad names
    std::cerr << "overwatch_behavior: " << e.what() << '\n';
    return 2;
  }
}
