#include "overwatch/dds/qos_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "overwatch/dds/errors.hpp"

namespace overwatch::dds {

namespace {

// One node of the file with its dotted key, so that every failure names the place.
struct Field {
  const std::string& file;
  std::string key;
  YAML::Node node;

  [[noreturn]] void Fail(const std::string& problem) const {
    const std::string value = node.IsScalar() ? node.Scalar() : std::string("(not a value)");
    throw ConfigError(file + ": " + key + ": " + value + ": " + problem);
  }
  std::string Scalar() const {
    if (!node.IsScalar()) Fail("must be a single value");
    return node.Scalar();
  }
};

template <class Enum>
Enum ParseEnum(const Field& f, const std::vector<Enum>& values) {
  const std::string text = f.Scalar();
  std::string allowed;
  for (Enum v : values) {
    if (text == to_string(v)) return v;
    allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(v));
  }
  f.Fail("must be one of " + allowed);
}

std::optional<Duration> ParseDuration(const Field& f) {
  const std::string text = f.Scalar();
  if (text == "infinite") return std::nullopt;
  static const std::regex kForm(R"(([0-9]+(\.[0-9]+)?) *(ns|us|ms|s))");
  std::smatch m;
  if (!std::regex_match(text, m, kForm)) {
    f.Fail("must be infinite or a number with a unit ns, us, ms or s (e.g. 500ms)");
  }
  const double scale = m[3] == "ns" ? 1.0 : m[3] == "us" ? 1e3 : m[3] == "ms" ? 1e6 : 1e9;
  const double ns = std::stod(m[1]) * scale;
  if (ns < 1.0 || ns > 1e18) f.Fail("must be in [1ns, 1e9s] (or infinite)");
  return Duration(static_cast<std::int64_t>(std::llround(ns)));
}

std::int32_t ParseDepth(const Field& f) {
  const std::string text = f.Scalar();
  static const std::regex kInt("[0-9]{1,9}");
  if (!std::regex_match(text, kInt)) f.Fail("must be an integer in [1, 10000]");
  const long v = std::stol(text);
  if (v < 1 || v > 10000) f.Fail("must be an integer in [1, 10000]");
  return static_cast<std::int32_t>(v);
}

QosPatch ParsePatch(const std::string& file, const std::string& prefix, const YAML::Node& map) {
  if (!map.IsMap()) Field{file, prefix, map}.Fail("must be a map of QoS keys");
  QosPatch p;
  for (const auto& kv : map) {
    const std::string name = kv.first.Scalar();
    const Field f{file, prefix + "." + name, kv.second};
    if (name == "reliability") {
      p.reliability = ParseEnum(f, std::vector{Reliability::kBestEffort, Reliability::kReliable});
    } else if (name == "durability") {
      p.durability = ParseEnum(f, std::vector{Durability::kVolatile, Durability::kTransientLocal});
    } else if (name == "history") {
      p.history = ParseEnum(f, std::vector{History::kKeepLast, History::kKeepAll});
    } else if (name == "depth") {
      p.depth = ParseDepth(f);
    } else if (name == "deadline") {
      p.deadline = ParseDuration(f);
    } else if (name == "lifespan") {
      p.lifespan = ParseDuration(f);
    } else if (name == "liveliness") {
      p.liveliness = ParseEnum(f, std::vector{LivelinessKind::kAutomatic,
                                              LivelinessKind::kManualByParticipant,
                                              LivelinessKind::kManualByTopic});
    } else if (name == "liveliness_lease") {
      p.liveliness_lease = ParseDuration(f);
    } else {
      Field{file, prefix + "." + name, kv.first}.Fail(
          "unknown key (allowed: reliability, durability, history, depth, deadline, lifespan, "
          "liveliness, liveliness_lease)");
    }
  }
  return p;
}

const QosProfile* FindNamed(const std::string& name) {
  for (const QosProfile& p : NamedProfiles()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string NamedList() {
  std::string out;
  for (const QosProfile& p : NamedProfiles()) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

YAML::Node ReadYaml(const std::string& file) {
  if (!std::ifstream(file).good()) throw ConfigError(file + ": cannot be read (QoS file)");
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace

QosProfile QosPatch::ApplyTo(QosProfile q) const {
  if (reliability) q.reliability = *reliability;
  if (durability) q.durability = *durability;
  if (history) q.history = *history;
  if (depth) q.depth = *depth;
  if (deadline) q.deadline = *deadline;
  if (lifespan) q.lifespan = *lifespan;
  if (liveliness) q.liveliness = *liveliness;
  if (liveliness_lease) q.liveliness_lease = *liveliness_lease;
  return q;
}

QosFile QosFile::Load(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node root = ReadYaml(file);
  if (!root.IsMap()) Field{file, "(top level)", root}.Fail("must be a map with key profiles");
  QosFile out;
  out.path_ = path;
  for (const auto& kv : root) {
    if (kv.first.Scalar() != "profiles") {
      Field{file, kv.first.Scalar(), kv.first}.Fail("unknown key (allowed: profiles)");
    }
  }
  const YAML::Node profiles = root["profiles"];
  if (!profiles.IsMap()) Field{file, "profiles", profiles}.Fail("must be a map of profiles");
  for (const auto& kv : profiles) {
    const std::string name = kv.first.Scalar();
    const QosProfile* base = FindNamed(name);
    if (base == nullptr) {
      Field{file, "profiles." + name, kv.first}.Fail("unknown profile (allowed: " + NamedList() + ")");
    }
    QosPatch patch = ParsePatch(file, "profiles." + name, kv.second);
    try {
      patch.ApplyTo(*base).Validate();
    } catch (const std::invalid_argument& e) {
      throw ConfigError(file + ": profiles." + name + ": " + e.what());
    }
    out.patches_[name] = std::move(patch);
  }
  return out;
}

QosFile QosFile::FromEnvironment() {
  const char* file = std::getenv(kQosFileEnvVar);
  if (file == nullptr || *file == '\0') return {};
  return Load(file);
}

QosProfile QosFile::Apply(const QosProfile& requested) const {
  const auto it = patches_.find(requested.name);
  return it == patches_.end() ? requested : it->second.ApplyTo(requested);
}

std::string FormatDuration(const std::optional<Duration>& d) {
  if (!d) return "infinite";
  const std::int64_t ns = d->count();
  if (ns % 1'000'000'000 == 0) return std::to_string(ns / 1'000'000'000) + "s";
  if (ns % 1'000'000 == 0) return std::to_string(ns / 1'000'000) + "ms";
  if (ns % 1'000 == 0) return std::to_string(ns / 1'000) + "us";
  return std::to_string(ns) + "ns";
}

std::vector<std::pair<std::string, std::string>> QosKeyValues(const QosProfile& q) {
  return {{"reliability", std::string(to_string(q.reliability))},
          {"durability", std::string(to_string(q.durability))},
          {"history", std::string(to_string(q.history))},
          {"depth", std::to_string(q.depth)},
          {"deadline", FormatDuration(q.deadline)},
          {"lifespan", FormatDuration(q.lifespan)},
          {"liveliness", std::string(to_string(q.liveliness))},
          {"liveliness_lease", FormatDuration(q.liveliness_lease)}};
}

}  // namespace overwatch::dds
