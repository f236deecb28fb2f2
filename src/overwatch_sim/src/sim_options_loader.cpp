// YAML -> SimOptions, table-driven over the fields of sim_options.hpp.
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "overwatch/sim/sim_options.hpp"
#include "overwatch/util/yaml_field.hpp"

namespace overwatch::sim {
namespace {

using util::YamlField;
constexpr util::ErrorFn kFail = &util::ThrowConfigError<SimOptionsError>;

struct FieldRef {
  const char* name;
  std::variant<double*, int*, bool*> target;
};

struct Section {
  const char* name;
  std::vector<FieldRef> fields;
};

std::vector<Section> Sections(SimOptions& o) {
  BaseOptions& b = o.base;
  SonarSimOptions& s = o.sonar;
  CameraOptions& c = o.camera;
  LadarOptions& l = o.ladar;
  return {
      {"base", {{"radius_m", &b.radius_m}, {"width_m", &b.width_m}, {"length_m", &b.length_m},
                {"height_m", &b.height_m}, {"max_speed_mps", &b.max_speed_mps},
                {"max_yaw_rate_radps", &b.max_yaw_rate_radps},
                {"max_linear_accel_mps2", &b.max_linear_accel_mps2},
                {"max_angular_accel_radps2", &b.max_angular_accel_radps2},
                {"max_substep_s", &b.max_substep_s}, {"contact_margin_m", &b.contact_margin_m}}},
      {"sonar", {{"rays_per_cone", &s.rays_per_cone}, {"noise_sigma_m", &s.noise_sigma_m},
                 {"noise_sigma_fraction", &s.noise_sigma_fraction},
                 {"dropout_probability", &s.dropout_probability}}},
      {"camera", {{"width_px", &c.width_px}, {"height_px", &c.height_px},
                  {"hfov_rad", &c.hfov_rad}, {"mount_forward_m", &c.mount_forward_m},
                  {"lateral_offset_m", &c.lateral_offset_m},
                  {"mount_height_m", &c.mount_height_m}, {"pan_min_rad", &c.pan_min_rad},
                  {"pan_max_rad", &c.pan_max_rad}, {"pan_rate_radps", &c.pan_rate_radps},
                  {"noise_sigma", &c.noise_sigma}, {"gain_spread", &c.gain_spread},
                  {"gain_drift_amplitude", &c.gain_drift_amplitude},
                  {"gain_drift_period_s", &c.gain_drift_period_s},
                  {"distance_shading_per_m", &c.distance_shading_per_m},
                  {"distance_shading_floor", &c.distance_shading_floor}}},
      {"compass", {{"noise_sigma_rad", &o.compass.noise_sigma_rad}}},
      {"odometry", {{"wheel_scale_sigma", &o.odometry.wheel_scale_sigma},
                    {"wheel_noise_sigma_mps", &o.odometry.wheel_noise_sigma_mps}}},
      {"ladar", {{"enabled", &l.enabled}, {"beams", &l.beams}, {"fov_rad", &l.fov_rad},
                 {"range_max_m", &l.range_max_m}, {"range_min_m", &l.range_min_m},
                 {"noise_sigma_m", &l.noise_sigma_m}, {"mount_forward_m", &l.mount_forward_m}}},
  };
}

void ReadField(const YamlField& f, const FieldRef& ref) {
  if (auto* d = std::get_if<double*>(&ref.target)) **d = f.AsDouble();
  if (auto* i = std::get_if<int*>(&ref.target)) **i = f.AsInt();
  if (auto* b = std::get_if<bool*>(&ref.target)) **b = f.AsBool();
}

}  // namespace

SimOptions ParseSimOptionsText(const std::string& yaml_text, const std::string& source,
                               const SimOptions& defaults) {
  const YAML::Node doc = util::ParseYamlDocument(yaml_text, source, kFail);
  SimOptions o = defaults;
  if (doc.IsNull()) return o;  // an empty file keeps the defaults
  const YamlField root(doc, source, "", kFail);
  root.RejectUnknownKeys({"base", "sonar", "camera", "compass", "odometry", "ladar"});
  for (const Section& section : Sections(o)) {
    const YamlField sf = root.Optional(section.name);
    if (!sf.IsDefined()) continue;
    std::vector<const char*> names;
    for (const FieldRef& ref : section.fields) names.push_back(ref.name);
    sf.RejectUnknownKeys(names);
    for (const FieldRef& ref : section.fields) {
      const YamlField f = sf.Optional(ref.name);
      if (f.IsDefined()) ReadField(f, ref);
    }
  }
  util::ValidateLoaded<SimOptionsError>(source, [&o] { o.Validate(); });  // keys = field names
  return o;
}

SimOptions LoadSimOptions(const std::string& path, const SimOptions& defaults) {
  return ParseSimOptionsText(util::ReadConfigFile(path, kFail), path, defaults);
}

}  // namespace overwatch::sim
