#pragma once
// A YAML node together with its path in the document, so that every conversion failure becomes
// the loader's ConfigError (sim::ArenaError, sim::SimOptionsError, robot::RobotConfigError)
// naming the file, the key (e.g. `robots.r4[1]`) and the problem with the offending value.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace overwatch::util {

// Throws the loader's error for (file, key, problem); never returns (ThrowConfigError<E>).
using ErrorFn = void (*)(const std::string& file, const std::string& key,
                         const std::string& problem);

class YamlField {
 public:
  YamlField(YAML::Node node, std::string file, std::string path, ErrorFn fail);

  const std::string& path() const { return path_; }
  bool IsDefined() const { return node_.IsDefined() && !node_.IsNull(); }
  const YAML::Node& node() const { return node_; }

  // Map access. Required throws "missing required key"; Optional returns an undefined field.
  YamlField Required(const std::string& key) const;
  YamlField Optional(const std::string& key) const;
  // Rejects keys outside `allowed` ("unknown key ..."); requires this to be a map.
  void RejectUnknownKeys(const std::vector<const char*>& allowed) const;

  // Sequence access; ExpectSequence checks the kind and (when exact_size >= 0) the length.
  std::size_t ExpectSequence(int exact_size = -1, std::size_t min_size = 0) const;
  YamlField At(std::size_t index) const;

  double AsDouble() const;
  int AsInt() const;
  bool AsBool() const;
  std::string AsString() const;

  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  std::string Describe() const;  // the offending value, quoted and shortened, for messages
  void ExpectMap() const;

  YamlField Child(YAML::Node node, std::string path) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  ErrorFn fail_;
};

// One field of an options struct as a loader's table names it: its key in the section's map
// and where its value goes.
struct FieldRef {
  const char* name;
  std::variant<double*, int*, bool*> target;
};

enum class Presence : std::uint8_t {
  kOptional,  // a key left out keeps the target's current value
  kRequired,  // a key left out is "missing required key"
};

// Reads the map `section` into the targets of `fields`, rejecting keys that are not among them.
void ReadFields(const YamlField& section, const std::vector<FieldRef>& fields, Presence presence);

// The text of a configuration file; fail(path, "<document>", "cannot open the file") when it
// cannot be read.
std::string ReadConfigFile(const std::string& path, ErrorFn fail);
// The parsed document; fail(source, "<document>", "YAML syntax error at line L, column C: ...")
// on a syntax error. An empty text gives a null node.
YAML::Node ParseYamlDocument(const std::string& text, const std::string& source, ErrorFn fail);

}  // namespace overwatch::util
