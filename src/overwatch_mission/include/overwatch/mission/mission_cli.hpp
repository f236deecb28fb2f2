#pragma once
// `overwatch mission`: the command line of the one-process runner (docs/mission.md). Split from
// main() so that tests can run the command in-process and check its exit code and output.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "overwatch/mission/mission_options.hpp"

namespace overwatch::mission {

enum class ExitCode : int { kSuccess = 0, kMissionFailed = 1, kBadInput = 2 };

struct MissionCliArgs {
  std::string arena;
  std::uint64_t seed = 1;
  std::string report;                 // empty: <out_dir>/report.json when out_dir is given
  std::string out_dir;
  bool realtime = false;
  bool no_frames = false;
  bool quiet = false;                 // no progress line
  std::string log_level;              // empty: OVERWATCH_LOG_LEVEL, else info
  std::string robot_config;           // empty: robot::DefaultRobotConfigPath() (ATRV-Jr)
  std::string camera_size;            // empty: the robot config's image size
  std::vector<std::uint64_t> drop_messages;  // 1-based message numbers to drop (all lines)
  double msg_delay_ms = 0;
  double msg_jitter_ms = 0;
  std::string share_cover = "off";    // --share-cover on|off: MissionOptions::share_cover
  MissionOptions options;             // rates, times, channel: filled by the option parser
};

// Registers the `mission` subcommand on app, writing into args.
CLI::App* AddMissionCommand(CLI::App& app, MissionCliArgs& args);

// Runs the mission described by args. Progress and errors go to err, the summary and where the
// report and pictures are to out. Never throws: bad input is one line on err and kBadInput.
ExitCode RunMissionCommand(MissionCliArgs args, std::ostream& out, std::ostream& err);

// The whole `overwatch` command line (argv[0] included), as main() runs it.
int RunOverwatch(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace overwatch::mission
