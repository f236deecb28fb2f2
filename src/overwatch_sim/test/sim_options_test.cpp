#include "overwatch/sim/sim_options.hpp"

#include <gtest/gtest.h>

#include "overwatch/util/option_error.hpp"

namespace overwatch::sim {
namespace {

const std::string kData = OVERWATCH_SIM_TEST_DATA_DIR;

void ExpectError(const std::string& text, const std::string& key, const std::string& problem) {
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
  o.camera.hfov_rad = 3.0;
  try {
    o.Validate();
    ADD_FAILURE();
  } catch (const util::OptionError& e) {  // typed: the loader reads field and problem
    EXPECT_STREQ(e.what(), "camera.hfov_rad = 3: must be in (0.1, 2.6]");
    EXPECT_EQ(e.field(), "camera.hfov_rad");
  }
}

TEST(SimOptions, FileOverridesOnlyWhatItNames) {
  const SimOptions o = LoadSimOptions(kData + "/sim_options.yaml");
  EXPECT_DOUBLE_EQ(o.base.max_speed_mps, 0.6);
  EXPECT_EQ(o.camera.width_px, 640);
  EXPECT_EQ(o.camera.height_px, 480);
  EXPECT_DOUBLE_EQ(o.camera.hfov_rad, 0.9);
  EXPECT_FALSE(o.ladar.enabled);
  EXPECT_DOUBLE_EQ(o.base.radius_m, SimOptions{}.base.radius_m);
  EXPECT_DOUBLE_EQ(o.sonar.dropout_probability, SimOptions{}.sonar.dropout_probability);
  EXPECT_NO_THROW(ParseSimOptionsText("", "empty.yaml"));
}

TEST(SimOptions, BadFilesNameKeyAndProblem) {
  ExpectError("camra: {width_px: 10}\n", "camra", "unknown key");
  ExpectError("camera: {widht_px: 10}\n", "camera.widht_px", "unknown key");
  ExpectError("camera: {width_px: wide}\n", "camera.width_px", "expected an integer");
  ExpectError("camera: {hfov_rad: 3.0}\n", "camera.hfov_rad", "must be in (0.1, 2.6], got 3");
  ExpectError("base: {max_speed_mps: 0.7}\n", "base.max_speed_mps", "got 0.7");
  ExpectError("ladar: {enabled: maybe}\n", "ladar.enabled", "expected true or false");
  ExpectError("ladar: {range_min_m: 9}\n", "ladar.range_min_m", "must be");
  ExpectError("camera: [1, 2]\n", "camera", "expected a map");
  ExpectError("base: {radius_m: [1\n", "<document>", "YAML syntax error");
  try {
    LoadSimOptions(kData + "/missing.yaml");
    ADD_FAILURE();
  } catch (const util::ConfigError& e) {  // the common base of every loader's errors
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace overwatch::sim
