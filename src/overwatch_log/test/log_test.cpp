#include "overwatch/log/log.hpp"

#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

namespace overwatch::log {
namespace {

struct Captured {
  std::ostringstream text;
  spdlog::sink_ptr sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(text);
};

TEST(Log, EveryLineCarriesTheNodeNameAndTheLevel) {
  Captured out;
  Init("r4/bridge", "info", out.sink);
  spdlog::info("connected to {}", "the world");
  spdlog::warn("no drive command for {} ms", 500);
  const std::string text = out.text.str();
  EXPECT_NE(text.find("] [r4/bridge] [info] connected to the world\n"), std::string::npos) << text;
  EXPECT_NE(text.find("] [r4/bridge] [warning] no drive command for 500 ms\n"), std::string::npos)
      << text;
}

TEST(Log, TakeLogLevelFlagRemovesTheFlagAndKeepsTheRest) {
  std::string a0 = "bench", a1 = "--benchmark_filter=X", a2 = "--log-level=debug", a3 = "-v",
              a4 = "--log-level=warn";
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  int argc = 5;
  EXPECT_EQ(TakeLogLevelFlag(argc, argv), "warn");  // the last one wins
  ASSERT_EQ(argc, 3);
  EXPECT_STREQ(argv[0], "bench");
  EXPECT_STREQ(argv[1], "--benchmark_filter=X");
  EXPECT_STREQ(argv[2], "-v");
  EXPECT_EQ(argv[3], nullptr);
  int none_argc = 3;
  EXPECT_EQ(TakeLogLevelFlag(none_argc, argv), "");
  EXPECT_EQ(none_argc, 3);
}

TEST(Log, TheLevelFiltersLines) {
  Captured out;
  Init("world", "warn", out.sink);
  spdlog::info("hidden");
  spdlog::debug("hidden too");
  spdlog::error("shown");
  const std::string text = out.text.str();
  EXPECT_EQ(text.find("hidden"), std::string::npos) << text;
  EXPECT_NE(text.find("[world] [error] shown"), std::string::npos) << text;
}

TEST(Log, TheEnvironmentGivesTheLevelWhenNoOptionDoes) {
  Captured out;
  ASSERT_EQ(setenv(kLevelEnvVar, "error", 1), 0);
  Init("map_server", {}, out.sink);
  spdlog::warn("hidden");
  spdlog::error("shown");
  ASSERT_EQ(unsetenv(kLevelEnvVar), 0);
  EXPECT_EQ(out.text.str().find("hidden"), std::string::npos);
  EXPECT_NE(out.text.str().find("shown"), std::string::npos);
}

TEST(Log, TheOptionWinsOverTheEnvironment) {
  Captured out;
  ASSERT_EQ(setenv(kLevelEnvVar, "off", 1), 0);
  Init("map_server", "debug", out.sink);
  spdlog::debug("shown");
  ASSERT_EQ(unsetenv(kLevelEnvVar), 0);
  EXPECT_NE(out.text.str().find("[debug] shown"), std::string::npos);
}

TEST(Log, BadLevelsAreRejectedNamingWhereTheyCameFrom) {
  try {
    ParseLevel("loud");
    FAIL() << "accepted 'loud'";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "--log-level: 'loud' is not a log level (trace, debug, info, warn, error, "
                 "critical, off)");
  }
  ASSERT_EQ(setenv(kLevelEnvVar, "verbose", 1), 0);
  EXPECT_THROW(LevelFromEnvironment(), std::invalid_argument);
  try {
    Init("x");
    FAIL() << "accepted OVERWATCH_LOG_LEVEL=verbose";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("OVERWATCH_LOG_LEVEL: 'verbose'"), std::string::npos);
  }
  ASSERT_EQ(unsetenv(kLevelEnvVar), 0);
  EXPECT_EQ(ParseLevel("error"), spdlog::level::err);
  EXPECT_EQ(ParseLevel("off"), spdlog::level::off);
}

TEST(Log, TheOptionIsParsedByCli11) {
  CLI::App app;
  std::string level;
  AddLogLevelOption(app, level);
  const char* argv[] = {"prog", "--log-level", "trace"};
  app.parse(3, const_cast<char**>(argv));
  EXPECT_EQ(level, "trace");
}

// ParseAndInit: go on after a good command line; one line and exit 2 for a bad option or level.
TEST(Log, ParseAndInitGoesOnOrGivesTheExitCode) {
  ASSERT_EQ(unsetenv(kLevelEnvVar), 0);
  struct Case {
    std::vector<const char*> argv;
    std::optional<int> code;
    std::string line;
  };
  const std::vector<Case> cases = {
      {{"prog", "--log-level", "debug"}, std::nullopt, ""},
      {{"prog"}, std::nullopt, ""},
      {{"prog", "--log-level", "loud"}, kBadInputExitCode,
       "prog: --log-level: 'loud' is not a log level (trace, debug, info, warn, error, critical, off)\n"},
      {{"prog", "--bogus"}, kBadInputExitCode, "prog: The following argument was not expected: --bogus\n"},
  };
  for (const Case& c : cases) {
    CLI::App app;
    std::string level;
    AddLogLevelOption(app, level);
    std::ostringstream err;
    EXPECT_EQ(ParseAndInit(app, static_cast<int>(c.argv.size()), c.argv.data(), "prog", level, err),
              c.code) << c.argv.back();
    EXPECT_EQ(err.str(), c.line);
  }
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::info);  // the last good Init
}

}  // namespace
}  // namespace overwatch::log
