#pragma once
// A bad configuration file (arena, simulator options, robot config). what() is one line:
// "<file>: <key>: <problem>", key being a YAML path such as `robots.r4[1]` or `camera.hfov_rad`
// (`<document>` when the file cannot be read or parsed). Each loader throws its own subclass
// (sim::ArenaError, sim::SimOptionsError, robot::RobotConfigError); catch ConfigError for all.
#include <stdexcept>
#include <string>

#include "overwatch/util/option_error.hpp"

namespace overwatch::util {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string key_;
  std::string problem_;
};

// Throws Error(file, key, problem): the loaders' error constructors as one function type, for
// YamlField (ErrorFn).
template <typename Error>
[[noreturn]] void ThrowConfigError(const std::string& file, const std::string& key,
                                   const std::string& problem) {
  throw Error(file, key, problem);
}

// Calls validate() and turns an OptionError it throws into Error(file, field, "<problem>, got
// <value>"): how a loader reports a struct that parsed but that Validate() rejects. The field
// names of the options a file describes are their YAML keys, so field is the key.
template <typename Error, typename Validate>
void ValidateLoaded(const std::string& file, Validate&& validate) {
  try {
    validate();
  } catch (const OptionError& e) {
    throw Error(file, e.field(), e.Detail());
  }
}

}  // namespace overwatch::util
