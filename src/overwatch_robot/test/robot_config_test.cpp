#include "overwatch/robot/robot_config.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "overwatch/util/option_error.hpp"

namespace overwatch::robot {
namespace {

const std::string kShipped = OVERWATCH_ROBOTS_DIR "/atrv_jr.yaml";

std::string ShippedText() {
  std::ifstream in(kShipped);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped file with the first occurrence of `from` replaced by `to`.
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = ShippedText();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void ExpectError(const std::string& text, const std::string& key, const std::string& problem) {
  try {
    ParseRobotConfigText(text, "robot.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const RobotConfigError& e) {
    EXPECT_EQ(e.file(), "robot.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(RobotConfig, TheShippedDefaultLoadsAndIsValid) {
  const RobotConfig c = LoadRobotConfig(kShipped);
  EXPECT_NO_THROW(c.Validate());
  EXPECT_EQ(c.source, kShipped);
  EXPECT_EQ(c.sonar.SideOf(8), SonarSide::kFront);
}

TEST(RobotConfig, DefaultConstructedIsInvalid) {
  // No calibration may come from code defaults: only from a file.
  EXPECT_THROW(RobotConfig{}.Validate(), util::OptionError);
}

TEST(RobotConfig, BadValuesNameTheFileKeyValueAndRange) {
  ExpectError(Edited("hfov_rad: 1.0472", "hfov_rad: 3"), "camera.hfov_rad",
              "must be in (0.1, 2.6], got 3");
  ExpectError(Edited("width_px: 320", "width_px: 8"), "camera.width_px", "got 8");
  ExpectError(Edited("radius_m: 0.40", "radius_m: 0"), "base.radius_m", "must be in (0.1, 1]");
  ExpectError(Edited("x_m: 0.40, y_m: 0.00", "x_m: 9, y_m: 0.00"), "sonar.mounts[8].x_m",
              "must be in [-2, 2], got 9");
  ExpectError(Edited("min_range_m: 0.15", "min_range_m: 6"), "sonar.min_range_m", "got 6");
  ExpectError(Edited("range_min_m: 0.05", "range_min_m: 9"), "ladar.range_min_m", "got 9");
  ExpectError(Edited("model: ATRV-Jr", "model: ''"), "model", "must not be empty");
}

TEST(RobotConfig, BadShapesNameTheKey) {
  ExpectError(Edited("  pan_rate_radps: 2.0\n", ""), "camera.pan_rate_radps",
              "missing required key");
  ExpectError(Edited("  hfov_rad:", "  hfvo_rad:"), "camera.hfvo_rad", "unknown key");
  ExpectError(Edited("width_px: 320", "width_px: wide"), "camera.width_px",
              "expected an integer");
  ExpectError(Edited("yaw_deg: 0, side: front}", "yaw_deg: 0, side: ahead}"),
              "sonar.mounts[8].side", "expected front, rear, left or right, got 'ahead'");
  ExpectError(Edited("yaw_deg: 0,", "yaw_deg: 200,"), "sonar.mounts[8].yaw_deg",
              "must be in [-180, 180], got 200");
  ExpectError(Edited("    - {x_m: -0.40, y_m: -0.10, yaw_deg: -170, side: rear}    # 16\n", ""),
              "sonar.mounts", "expected a list of 17 values, got 16");
  ExpectError(Edited("fitted: true", "fitted: maybe"), "ladar.fitted", "expected true or false");
  ExpectError("model: [1\n", "<document>", "YAML syntax error");
  ExpectError("[]\n", "<document>", "expected a map");
  EXPECT_THROW(LoadRobotConfig("/nonexistent/robot.yaml"), RobotConfigError);
}

TEST(RobotConfig, ARobotWithoutLadarNeedsNoLadarGeometry) {
  const RobotConfig c = ParseRobotConfigText(
      Edited("  fitted: true\n  beams: 181\n", "  fitted: false\n  beams: 0\n"), "robot.yaml");
  EXPECT_FALSE(c.ladar.fitted);
  const std::string text = ShippedText();
  const std::string bare = text.substr(0, text.find("ladar:")) + "ladar: {fitted: false}\n";
  EXPECT_NO_THROW(ParseRobotConfigText(bare, "robot.yaml"));
}

TEST(RobotConfigs, OneConfigForEveryRobotAndExceptionsByName) {
  RobotConfig atrv = LoadRobotConfig(kShipped);
  RobotConfig wide = atrv;
  wide.model = "wide";
  wide.camera.hfov_rad = 2.0;
  RobotConfigs configs(atrv);
  configs.Set("r5", wide);
  EXPECT_EQ(configs.For("r4").model, "ATRV-Jr");
  EXPECT_EQ(configs.For("r5").model, "wide");
  EXPECT_NO_THROW(configs.Validate());
  wide.camera.hfov_rad = 3.0;
  configs.Set("r6", wide);
  EXPECT_THROW(configs.Validate(), util::OptionError);
}

}  // namespace
}  // namespace overwatch::robot
