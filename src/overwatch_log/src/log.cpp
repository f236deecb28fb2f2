#include "overwatch/log/log.hpp"

#include <array>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <utility>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace overwatch::log {
namespace {

constexpr std::array<std::pair<std::string_view, spdlog::level::level_enum>, 7> kLevels{{
    {"trace", spdlog::level::trace},
    {"debug", spdlog::level::debug},
    {"info", spdlog::level::info},
    {"warn", spdlog::level::warn},
    {"error", spdlog::level::err},
    {"critical", spdlog::level::critical},
    {"off", spdlog::level::off},
}};

}  // namespace

spdlog::level::level_enum ParseLevel(std::string_view text, std::string_view what) {
  for (const auto& [name, level] : kLevels) {
    if (text == name) return level;
  }
  throw std::invalid_argument(std::string(what) + ": '" + std::string(text) +
                              "' is not a log level (trace, debug, info, warn, error, "
                              "critical, off)");
}

std::optional<spdlog::level::level_enum> LevelFromEnvironment() {
  const char* value = std::getenv(kLevelEnvVar);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return ParseLevel(value, kLevelEnvVar);
}

void AddLogLevelOption(CLI::App& app, std::string& level) {
  app.add_option("--log-level", level,
                 "trace, debug, info, warn, error, critical or off (default: $" +
                     std::string(kLevelEnvVar) + ", else info)");
}

std::string TakeLogLevelFlag(int& argc, char** argv) {
  constexpr std::string_view kFlag = "--log-level=";
  std::string level;
  int kept = 0;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.substr(0, kFlag.size()) == kFlag) {
      level = std::string(arg.substr(kFlag.size()));
    } else {
      argv[kept++] = argv[i];
    }
  }
  if (kept < argc) argv[kept] = nullptr;
  argc = kept;
  return level;
}

void Init(std::string_view node, std::string_view level_text, spdlog::sink_ptr sink) {
  const spdlog::level::level_enum level =
      level_text.empty() ? LevelFromEnvironment().value_or(spdlog::level::info)
                         : ParseLevel(level_text);
  if (!sink) sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>(std::string(node), std::move(sink));
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(level);
  logger->flush_on(spdlog::level::trace);  // every line reaches the launch logs at once
  spdlog::set_default_logger(std::move(logger));
}

std::optional<int> ParseAndInit(CLI::App& app, int argc, const char* const* argv,
                                std::string_view node, const std::string& level,
                                std::ostream& err) {
  try {
    app.parse(argc, argv);
    Init(node, level);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    err << node << ": " << e.what() << std::endl;
  } catch (const std::invalid_argument& e) {  // the log level
    err << node << ": " << e.what() << std::endl;
  }
  return kBadInputExitCode;
}

}  // namespace overwatch::log
