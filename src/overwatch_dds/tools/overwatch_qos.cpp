// overwatch_qos: checks a QoS file (qos_file.hpp) and prints the effective named profiles as
// JSON, one object per profile, keys as in the file:
//
//   overwatch_qos [FILE]        FILE, else OVERWATCH_QOS_FILE, else the built-in values
//
// {"file": "...", "profiles": {"messages": {"reliability": "best_effort", ...}, ...}}
// Exit codes: 0 valid, 2 bad file or arguments (one line on stderr). No DDS entity is made.
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/qos_file.hpp"
#include "overwatch/log/log.hpp"

namespace {

using overwatch::dds::QosProfile;

nlohmann::ordered_json ToJson(const QosProfile& q) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [key, value] : overwatch::dds::QosKeyValues(q)) {
    out[key] = key == "depth" ? nlohmann::ordered_json(q.depth) : nlohmann::ordered_json(value);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  CLI::App app("overwatch_qos: check a QoS file and print the effective named profiles");
  app.add_option("file", file, "QoS YAML (default: OVERWATCH_QOS_FILE, else built-ins)");
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_qos", log_level)) {
    return *code;
  }
  try {
    const overwatch::dds::QosFile qos =
        file.empty() ? overwatch::dds::QosFile::FromEnvironment() : overwatch::dds::QosFile::Load(file);
    nlohmann::ordered_json out{{"file", qos.empty() ? nullptr : nlohmann::ordered_json(qos.path().string())}};
    out["profiles"] = nlohmann::ordered_json::object();
    for (const QosProfile& p : overwatch::dds::NamedProfiles()) out["profiles"][p.name] = ToJson(qos.Apply(p));
    std::cout << out.dump(2) << std::endl;
  } catch (const overwatch::dds::DdsError& e) {
    std::cerr << "overwatch_qos: " << e.what() << std::endl;
    return overwatch::dds::kSetupExitCode;
  }
  return 0;
}
