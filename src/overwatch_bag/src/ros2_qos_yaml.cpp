#include <sstream>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "one_line.hpp"
#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::bag {

namespace {

// rmw's RMW_DURATION_INFINITE as rosbag2 writes it.
constexpr std::uint64_t kInfiniteSec = 9223372036ull;
constexpr std::uint64_t kInfiniteNsec = 854775807ull;
constexpr std::uint64_t kNsPerSec = 1'000'000'000ull;

void Duration(std::ostringstream& out, const char* key, const std::optional<std::uint64_t>& ns) {
  out << "  " << key << ":\n";
  out << "    sec: " << (ns ? *ns / kNsPerSec : kInfiniteSec) << "\n";
  out << "    nsec: " << (ns ? *ns % kNsPerSec : kInfiniteNsec) << "\n";
}

[[noreturn]] void Bad(const std::string& key, const std::string& value) {
  throw std::invalid_argument("offered_qos_profiles: " + key + ": bad value \"" +
                              detail::OneLine(value) + "\"");
}

// An integer (rmw's enum value) or one of the names newer rosbag2 writes.
template <class E>
E Enum(const YAML::Node& node, const char* key,
       std::initializer_list<std::pair<const char*, E>> names, int max) {
  const YAML::Node v = node[key];
  if (!v || !v.IsScalar()) Bad(key, "(missing)");
  const std::string s = v.Scalar();
  for (const auto& [name, value] : names) {
    if (s == name) return value;
  }
  try {
    std::size_t used = 0;
    const int i = std::stoi(s, &used);
    if (used == s.size() && i >= 0 && i <= max) return static_cast<E>(i);
  } catch (const std::exception&) {
  }
  Bad(key, s);
}

std::optional<std::uint64_t> ParseDuration(const YAML::Node& node, const char* key) {
  const YAML::Node d = node[key];
  try {
    const auto sec = d["sec"].as<std::uint64_t>();
    const auto nsec = d["nsec"].as<std::uint64_t>();
    if (sec >= 0x7FFFFFFFull) return std::nullopt;  // every infinity rmw has used (>= 68 years)
    return sec * kNsPerSec + nsec;
  } catch (const YAML::Exception&) {
    Bad(key, "(not {sec, nsec})");
  }
}

}  // namespace

bool operator==(const RecordedQos& a, const RecordedQos& b) {
  return a.history == b.history && a.depth == b.depth && a.reliability == b.reliability &&
         a.durability == b.durability && a.deadline_ns == b.deadline_ns &&
         a.lifespan_ns == b.lifespan_ns && a.liveliness == b.liveliness &&
         a.liveliness_lease_ns == b.liveliness_lease_ns;
}

std::string OfferedQosProfilesYaml(const std::vector<RecordedQos>& profiles) {
  std::ostringstream out;
  if (profiles.empty()) return "[]";
  for (const auto& p : profiles) {
    out << "- history: " << static_cast<int>(p.history) << "\n";
    out << "  depth: " << p.depth << "\n";
    out << "  reliability: " << static_cast<int>(p.reliability) << "\n";
    out << "  durability: " << static_cast<int>(p.durability) << "\n";
    Duration(out, "deadline", p.deadline_ns);
    Duration(out, "lifespan", p.lifespan_ns);
    out << "  liveliness: " << static_cast<int>(p.liveliness) << "\n";
    Duration(out, "liveliness_lease_duration", p.liveliness_lease_ns);
    out << "  avoid_ros_namespace_conventions: false\n";
  }
  std::string s = out.str();
  s.pop_back();  // rosbag2's YAML::Dump has no final newline
  return s;
}

std::vector<RecordedQos> ParseOfferedQosProfiles(const std::string& yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("offered_qos_profiles: not YAML: " + detail::OneLine(e.what()));
  }
  if (!root.IsSequence()) throw std::invalid_argument("offered_qos_profiles: not a list");
  using Q = RecordedQos;
  std::vector<RecordedQos> out;
  for (const auto& node : root) {
    // A scalar or list entry would make node[key] throw YAML::BadSubscript (found by fuzzing).
    if (!node.IsMap()) {
      throw std::invalid_argument("offered_qos_profiles: entry " + std::to_string(out.size() + 1) +
                                  ": not a map of QoS settings");
    }
    Q q;
    q.history = Enum<Q::History>(node, "history", {{"system_default", Q::History::kSystemDefault},
        {"keep_last", Q::History::kKeepLast}, {"keep_all", Q::History::kKeepAll},
        {"unknown", Q::History::kUnknown}}, 3);
    try {
      q.depth = node["depth"].as<std::uint32_t>();
    } catch (const YAML::Exception&) {
      Bad("depth", node["depth"] ? node["depth"].Scalar() : "(missing)");
    }
    q.reliability = Enum<Q::Reliability>(node, "reliability", {{"system_default", Q::Reliability::kSystemDefault},
        {"reliable", Q::Reliability::kReliable}, {"best_effort", Q::Reliability::kBestEffort},
        {"unknown", Q::Reliability::kUnknown}}, 3);
    q.durability = Enum<Q::Durability>(node, "durability", {{"system_default", Q::Durability::kSystemDefault},
        {"transient_local", Q::Durability::kTransientLocal}, {"volatile", Q::Durability::kVolatile},
        {"unknown", Q::Durability::kUnknown}}, 3);
    q.deadline_ns = ParseDuration(node, "deadline");
    q.lifespan_ns = ParseDuration(node, "lifespan");
    q.liveliness = Enum<Q::Liveliness>(node, "liveliness", {{"system_default", Q::Liveliness::kSystemDefault},
        {"automatic", Q::Liveliness::kAutomatic}, {"manual_by_topic", Q::Liveliness::kManualByTopic},
        {"unknown", Q::Liveliness::kUnknown}}, 4);
    q.liveliness_lease_ns = ParseDuration(node, "liveliness_lease_duration");
    out.push_back(q);
  }
  return out;
}

}  // namespace overwatch::bag
