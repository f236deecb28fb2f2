// YAML -> SimOptions, table-driven over the fields of sim_options.hpp.
#include <vector>

#include <yaml-cpp/yaml.h>

#include "overwatch/sim/sim_options.hpp"
#include "overwatch/util/yaml_field.hpp"

namespace overwatch::sim {
namespace {

using util::FieldRef;
using util::YamlField;
constexpr util::ErrorFn kFail = &util::ThrowConfigError<SimOptionsError>;

struct Section {
  const char* name;
  std::vector<FieldRef> fields;
};

std::vector<Section> Sections(SimOptions& o) {
  SonarSimOptions& s = o.sonar;
  CameraSimOptions& c = o.camera;
  return {
      {"physics", {{"max_substep_s", &o.physics.max_substep_s},
                   {"contact_margin_m", &o.physics.contact_margin_m}}},
      {"sonar", {{"exact_cone", &s.exact_cone}, {"rays_per_cone", &s.rays_per_cone},
                 {"noise_sigma_m", &s.noise_sigma_m},
                 {"noise_sigma_fraction", &s.noise_sigma_fraction},
                 {"dropout_probability", &s.dropout_probability}}},
      {"camera", {{"noise_sigma", &c.noise_sigma}, {"gain_spread", &c.gain_spread},
                  {"gain_drift_amplitude", &c.gain_drift_amplitude},
                  {"gain_drift_period_s", &c.gain_drift_period_s},
                  {"distance_shading_per_m", &c.distance_shading_per_m},
                  {"distance_shading_floor", &c.distance_shading_floor}}},
      {"compass", {{"noise_sigma_rad", &o.compass.noise_sigma_rad}}},
      {"odometry", {{"wheel_scale_sigma", &o.odometry.wheel_scale_sigma},
                    {"wheel_noise_sigma_mps", &o.odometry.wheel_noise_sigma_mps}}},
      {"ladar", {{"noise_sigma_m", &o.ladar.noise_sigma_m}}},
  };
}

}  // namespace

SimOptions ParseSimOptionsText(const std::string& yaml_text, const std::string& source,
                               const SimOptions& defaults) {
  const YAML::Node doc = util::ParseYamlDocument(yaml_text, source, kFail);
  SimOptions o = defaults;
  if (doc.IsNull()) return o;  // an empty file keeps the defaults
  const YamlField root(doc, source, "", kFail);
  std::vector<Section> sections = Sections(o);
  std::vector<const char*> names;
  for (const Section& section : sections) names.push_back(section.name);
  root.RejectUnknownKeys(names);
  for (const Section& section : sections) {
    const YamlField f = root.Optional(section.name);
    if (f.IsDefined()) util::ReadFields(f, section.fields, util::Presence::kOptional);
  }
  util::ValidateLoaded<SimOptionsError>(source, [&o] { o.Validate(); });  // keys = field names
  return o;
}

SimOptions LoadSimOptions(const std::string& path, const SimOptions& defaults) {
  return ParseSimOptionsText(util::ReadConfigFile(path, kFail), path, defaults);
}

}  // namespace overwatch::sim
