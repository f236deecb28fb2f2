// YAML -> RobotConfig (format: docs/simulator.md, "Robot configs"). Every key is required, so
// that a robot's calibration comes from its file and nowhere else.
#include <yaml-cpp/yaml.h>

#include "overwatch/robot/robot_config.hpp"
#include "overwatch/util/require.hpp"
#include "overwatch/util/yaml_field.hpp"

namespace overwatch::robot {
namespace {

using util::FieldRef;
using util::YamlField;
constexpr util::ErrorFn kFail = &util::ThrowConfigError<RobotConfigError>;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr SonarSide kSides[] = {SonarSide::kFront, SonarSide::kRear, SonarSide::kLeft,
                                SonarSide::kRight};

std::vector<FieldRef> BaseFields(BaseConfig& b) {
  return {{"radius_m", &b.radius_m},
          {"width_m", &b.width_m},
          {"length_m", &b.length_m},
          {"height_m", &b.height_m},
          {"max_speed_mps", &b.max_speed_mps},
          {"max_yaw_rate_radps", &b.max_yaw_rate_radps},
          {"max_linear_accel_mps2", &b.max_linear_accel_mps2},
          {"max_angular_accel_radps2", &b.max_angular_accel_radps2}};
}

std::vector<FieldRef> CameraFields(CameraConfig& c) {
  return {{"width_px", &c.width_px},
          {"height_px", &c.height_px},
          {"hfov_rad", &c.hfov_rad},
          {"mount_forward_m", &c.mount_forward_m},
          {"lateral_offset_m", &c.lateral_offset_m},
          {"mount_height_m", &c.mount_height_m},
          {"pan_min_rad", &c.pan_min_rad},
          {"pan_max_rad", &c.pan_max_rad},
          {"pan_rate_radps", &c.pan_rate_radps}};
}

std::vector<FieldRef> LadarFields(LadarConfig& l) {
  return {{"beams", &l.beams},
          {"fov_rad", &l.fov_rad},
          {"range_min_m", &l.range_min_m},
          {"range_max_m", &l.range_max_m},
          {"mount_forward_m", &l.mount_forward_m}};
}

SonarSide ReadSide(const YamlField& f) {
  const std::string name = f.AsString();
  for (SonarSide side : kSides) {
    if (to_string(side) == name) return side;
  }
  f.Fail("expected front, rear, left or right, got '" + name + "'");
}

SonarMount ReadMount(const YamlField& f) {
  f.RejectUnknownKeys({"x_m", "y_m", "yaw_deg", "side"});
  SonarMount m;
  m.x_m = f.Required("x_m").AsDouble();
  m.y_m = f.Required("y_m").AsDouble();
  const YamlField yaw = f.Required("yaw_deg");
  const double deg = yaw.AsDouble();
  if (!(deg >= -180.0 && deg <= 180.0)) {
    yaw.Fail("must be in [-180, 180], got " + util::FormatNumber(deg));
  }
  m.yaw_rad = deg * kDegToRad;
  m.side = ReadSide(f.Required("side"));
  return m;
}

SonarLayout ReadSonar(const YamlField& f) {
  f.RejectUnknownKeys({"beam_width_rad", "min_range_m", "max_range_m", "mounts"});
  SonarLayout s;
  s.beam_width_rad = f.Required("beam_width_rad").AsDouble();
  s.min_range_m = f.Required("min_range_m").AsDouble();
  s.max_range_m = f.Required("max_range_m").AsDouble();
  const YamlField mounts = f.Required("mounts");
  mounts.ExpectSequence(kNumSonars);
  for (std::size_t i = 0; i < s.mounts.size(); ++i) s.mounts[i] = ReadMount(mounts.At(i));
  return s;
}

LadarConfig ReadLadar(const YamlField& f) {
  LadarConfig l;
  std::vector<FieldRef> fields = LadarFields(l);
  fields.insert(fields.begin(), FieldRef{"fitted", &l.fitted});
  l.fitted = f.Required("fitted").AsBool();
  // Without a LADAR the geometry keys are optional (and not validated).
  util::ReadFields(f, fields, l.fitted ? util::Presence::kRequired : util::Presence::kOptional);
  return l;
}

}  // namespace

RobotConfig ParseRobotConfigText(const std::string& yaml_text, const std::string& source) {
  const YAML::Node doc = util::ParseYamlDocument(yaml_text, source, kFail);
  if (!doc.IsMap()) throw RobotConfigError(source, "<document>", "expected a map of robot config keys");
  const YamlField root(doc, source, "", kFail);
  root.RejectUnknownKeys({"model", "base", "camera", "sonar", "ladar"});
  RobotConfig c;
  c.source = source;
  c.model = root.Required("model").AsString();
  util::ReadFields(root.Required("base"), BaseFields(c.base), util::Presence::kRequired);
  util::ReadFields(root.Required("camera"), CameraFields(c.camera), util::Presence::kRequired);
  c.sonar = ReadSonar(root.Required("sonar"));
  c.ladar = ReadLadar(root.Required("ladar"));
  util::ValidateLoaded<RobotConfigError>(source, [&c] { c.Validate(); });  // keys = field names
  return c;
}

RobotConfig LoadRobotConfig(const std::string& path) {
  return ParseRobotConfigText(util::ReadConfigFile(path, kFail), path);
}

std::string DefaultRobotConfigPath() { return OVERWATCH_ROBOT_CONFIG_DIR "/atrv_jr.yaml"; }

}  // namespace overwatch::robot
