#pragma once
// QoS without recompiling: a YAML file that overrides the named profiles' settings (qos.hpp)
// for every entity a process creates through Writer<T>/Reader<T>. Format (every key optional):
//
//   profiles:
//     messages:                       # a name of NamedProfiles()
//       reliability: best_effort      # best_effort | reliable
//       durability: volatile          # volatile | transient_local
//       history: keep_last            # keep_last | keep_all
//       depth: 10                     # [1, 10000] with keep_last
//       deadline: infinite            # infinite | <number><ns|us|ms|s>, > 0
//       lifespan: infinite            # as deadline
//       liveliness: automatic         # automatic | manual_by_participant | manual_by_topic
//       liveliness_lease: 1s          # as deadline
//
// A key the file sets replaces the value the code (and a node's options) chose for every
// entity of that profile; a key it leaves out keeps the code's value. config/qos/default.yaml
// reproduces the built-in values exactly. Raw entities (tools, bags) are not affected: they
// mirror the QoS other endpoints announce.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

inline constexpr const char* kQosFileEnvVar = "OVERWATCH_QOS_FILE";

// The settings a file gives one profile; empty members are left as the code chose them.
struct QosPatch {
  std::optional<Reliability> reliability;
  std::optional<Durability> durability;
  std::optional<History> history;
  std::optional<std::int32_t> depth;
  std::optional<std::optional<Duration>> deadline;  // inner empty: infinite
  std::optional<std::optional<Duration>> lifespan;
  std::optional<LivelinessKind> liveliness;
  std::optional<std::optional<Duration>> liveliness_lease;

  QosProfile ApplyTo(QosProfile profile) const;
};

class QosFile {
 public:
  QosFile() = default;  // no file: every profile as the code chose it

  // Throws ConfigError, one line "<file>: <key>: <value>: <problem>" (or "<file>: line N: ..."
  // for YAML syntax): unreadable file, unknown profile or key, a bad value, or a profile that
  // fails QosProfile::Validate() once the file's keys are applied to its defaults.
  static QosFile Load(const std::filesystem::path& path);
  // OVERWATCH_QOS_FILE when set and non-empty, else no file. Throws as Load.
  static QosFile FromEnvironment();

  // `requested` with the keys the file sets for requested.name applied.
  QosProfile Apply(const QosProfile& requested) const;

  bool empty() const { return path_.empty(); }
  const std::filesystem::path& path() const { return path_; }
  const std::map<std::string, QosPatch>& patches() const { return patches_; }

 private:
  std::filesystem::path path_;
  std::map<std::string, QosPatch> patches_;  // by profile name
};

// "infinite" for empty, else the shortest exact form: "1s", "500ms", "250us", "7ns".
std::string FormatDuration(const std::optional<Duration>& d);

// The profile as a QoS file writes it: (key, value) for every key, in the file's order
// (depth as its decimal text). Loading them back gives the same profile.
std::vector<std::pair<std::string, std::string>> QosKeyValues(const QosProfile& profile);

}  // namespace overwatch::dds
