#include "overwatch/sim/sim_options.hpp"

#include <gtest/gtest.h>

#include "overwatch/util/option_error.hpp"

namespace overwatch::sim {
namespace {

const std::string kOptionsData = OVERWATCH_SIM_TEST_DATA_DIR;

void ExpectOptionsError(const std::string& text, const std::string& key, const std::string& problem) {
  try {
    ParseSimOptionsText(text, "opts.yaml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const SimOptionsError& e) {
    EXPECT_EQ(e.file(), "opts.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(SimOptions, DefaultsAreValid) { EXPECT_NO_THROW(SimOptions{}.Validate()); }

TEST(SimOptions, ValidateNamesTheFieldAndRange) {
  SimOptions o;
  o.camera.noise_sigma = 50;
  try {
    o.Validate();
    ADD_FAILURE();
  } catch (const util::OptionError& e) {  // typed: the loader reads field and problem
    EXPECT_STREQ(e.what(), "camera.noise_sigma = 50: must be in [0, 40]");
    EXPECT_EQ(e.field(), "camera.noise_sigma");
  }
}

TEST(SimOptions, FileOverridesOnlyWhatItNames) {
  const SimOptions o = LoadSimOptions(kOptionsData + "/sim_options.yaml");
  EXPECT_DOUBLE_EQ(o.physics.max_substep_s, 0.005);
  EXPECT_EQ(o.camera.noise_sigma, 0);
  EXPECT_DOUBLE_EQ(o.camera.gain_spread, 0.2);
  EXPECT_EQ(o.ladar.noise_sigma_m, 0);
  EXPECT_DOUBLE_EQ(o.physics.contact_margin_m, SimOptions{}.physics.contact_margin_m);
  EXPECT_DOUBLE_EQ(o.sonar.dropout_probability, SimOptions{}.sonar.dropout_probability);
  EXPECT_NO_THROW(ParseSimOptionsText("", "empty.yaml"));
}

TEST(SimOptions, TheSonarConeModelIsChosenByName) {
  EXPECT_TRUE(SimOptions{}.sonar.exact_cone);
  EXPECT_FALSE(ParseSimOptionsText("sonar: {exact_cone: false}\n", "o.yaml").sonar.exact_cone);
}

TEST(SimOptions, BadFilesNameKeyAndProblem) {
  ExpectOptionsError("camra: {noise_sigma: 1}\n", "camra", "unknown key");
  ExpectOptionsError("camera: {noise_sigam: 1}\n", "camera.noise_sigam", "unknown key");
  // Calibration is the robot config's, not the simulator's.
  ExpectOptionsError("camera: {width_px: 640}\n", "camera.width_px", "unknown key");
  ExpectOptionsError("sonar: {rays_per_cone: many}\n", "sonar.rays_per_cone", "expected an integer");
  ExpectOptionsError("sonar: {exact_cone: 1.5}\n", "sonar.exact_cone", "expected true or false");
  ExpectOptionsError("camera: {noise_sigma: 50}\n", "camera.noise_sigma", "must be in [0, 40], got 50");
  ExpectOptionsError("physics: {max_substep_s: 0.1}\n", "physics.max_substep_s", "got 0.1");
  ExpectOptionsError("ladar: {noise_sigma_m: -1}\n", "ladar.noise_sigma_m", "must be");
  ExpectOptionsError("camera: [1, 2]\n", "camera", "expected a map");
  ExpectOptionsError("physics: {max_substep_s: [1\n", "<document>", "YAML syntax error");
  try {
    LoadSimOptions(kOptionsData + "/missing.yaml");
    ADD_FAILURE();
  } catch (const util::ConfigError& e) {  // the common base of every loader's errors
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace overwatch::sim
