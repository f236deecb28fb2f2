#include "overwatch/util/config_error.hpp"

namespace overwatch::util {
namespace {

// Control characters become spaces and overlong text is cut, so what() stays one line even when
// the offending key itself is a multi-line YAML scalar.
std::string OneLine(const std::string& text, std::size_t max_len) {
  std::string out = text.size() > max_len ? text.substr(0, max_len) + "..." : text;
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return out;
}

}  // namespace

ConfigError::ConfigError(const std::string& file, const std::string& key,
                         const std::string& problem)
    : std::runtime_error(OneLine(file, 300) + ": " + OneLine(key.empty() ? "<document>" : key, 80) +
                         ": " + OneLine(problem, 300)),
      file_(file),
      key_(OneLine(key.empty() ? "<document>" : key, 80)),
      problem_(OneLine(problem, 300)) {}

}  // namespace overwatch::util
