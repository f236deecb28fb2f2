#pragma once
// The one logger of every overwatch executable (spdlog). Each process calls Init once, early in
// main, with its node name; every line then reads
//   [2026-12-17 05:27:47.123] [r4/bridge] [info] connected to the world
// on stderr. Libraries log through spdlog's default logger (spdlog::info(...)) and never
// configure it. The level comes from --log-level (AddLogLevelOption), else the environment
// variable OVERWATCH_LOG_LEVEL, else info.
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include <spdlog/common.h>
#include <spdlog/sinks/sink.h>

namespace CLI {
class App;
}

namespace overwatch::log {

inline constexpr const char* kLevelEnvVar = "OVERWATCH_LOG_LEVEL";

// "trace", "debug", "info", "warn", "error", "critical" or "off"; throws std::invalid_argument
// ("<what>: 'loud' is not a log level (trace, debug, info, warn, error, critical, off)").
spdlog::level::level_enum ParseLevel(std::string_view text, std::string_view what = "--log-level");

// The level from OVERWATCH_LOG_LEVEL, nullopt when unset or empty; throws std::invalid_argument
// naming the variable for a bad value.
std::optional<spdlog::level::level_enum> LevelFromEnvironment();

// Adds --log-level to app, storing the text in `level` (validated by ParseLevel in Init).
void AddLogLevelOption(CLI::App& app, std::string& level);

// For mains whose command line belongs to another library (Google Benchmark's): removes every
// "--log-level=LEVEL" from argv (argc shrinks, argv[argc] stays null) and returns the last
// LEVEL, empty when there is none. The level is checked by Init.
std::string TakeLogLevelFlag(int& argc, char** argv);

// Makes the default logger write "[time] [node] [level] message" to stderr (or to `sink`, for
// tests) at the given level: `level_text` when non-empty, else the environment's, else info.
// Throws std::invalid_argument for a bad level. Call once per process, before any thread logs.
void Init(std::string_view node, std::string_view level_text = {},
          spdlog::sink_ptr sink = nullptr);

// The start of every executable's main: parses app (which has AddLogLevelOption(app, level))
// and calls Init(node, level). Returns nullopt to go on, else the code main returns: 0 after
// --help (printed by CLI11), kBadInputExitCode after a bad option or log level, reported on
// err as one line "<node>: <what>".
inline constexpr int kBadInputExitCode = 2;
std::optional<int> ParseAndInit(CLI::App& app, int argc, const char* const* argv,
                                std::string_view node, const std::string& level,
                                std::ostream& err = std::cerr);

}  // namespace overwatch::log
