#pragma once
// A bad configuration file (arena or simulator options). what() is one line:
// "<file>: <key>: <problem>", key being a YAML path such as `robots.r4[1]` or `camera.hfov_rad`
// (`<document>` when the file cannot be read or parsed).
#include <stdexcept>
#include <string>

namespace overwatch::sim {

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

// The typed errors of each loader (catch ConfigError for both).
class ArenaError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

class SimOptionsError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

}  // namespace overwatch::sim
