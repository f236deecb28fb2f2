#include "overwatch/util/yaml_field.hpp"

#include <gtest/gtest.h>

#include <string>

#include "overwatch/util/config_error.hpp"

namespace overwatch::util {
namespace {

class TestError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

YamlField Root(const std::string& text) {
  return YamlField(ParseYamlDocument(text, "t.yaml", &ThrowConfigError<TestError>), "t.yaml", "",
                   &ThrowConfigError<TestError>);
}

// The loader's own error type, with file, key and problem.
void ExpectFailure(void (*read)(const YamlField&), const std::string& text, const std::string& key,
                   const std::string& problem) {
  try {
    read(Root(text));
    ADD_FAILURE() << "accepted: " << text;
  } catch (const TestError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

TEST(YamlField, ConversionFailuresNameTheKeyAndTheValue) {
  ExpectFailure([](const YamlField& f) { f.Required("a").Required("b").AsDouble(); },
                "a: {b: wide}", "a.b", "expected a number, got 'wide'");
  ExpectFailure([](const YamlField& f) { f.Required("a").At(1).AsInt(); }, "a: [1, 2.5]", "a[1]",
                "expected an integer");
  ExpectFailure([](const YamlField& f) { f.Required("missing"); }, "a: 1", "missing",
                "missing required key");
  ExpectFailure([](const YamlField& f) { f.RejectUnknownKeys({"a"}); }, "a: 1\nb: 2", "b",
                "unknown key (allowed: a)");
  ExpectFailure([](const YamlField& f) { f.Required("a").ExpectSequence(3); }, "a: [1, 2]", "a",
                "expected a list of 3 values, got 2");
}

TEST(YamlField, SyntaxErrorsAndMissingFilesAreTheLoadersError) {
  EXPECT_THROW(ParseYamlDocument("a: [1", "t.yaml", &ThrowConfigError<TestError>), TestError);
  EXPECT_THROW(ReadConfigFile("/nonexistent/t.yaml", &ThrowConfigError<TestError>), TestError);
  EXPECT_TRUE(ParseYamlDocument("", "t.yaml", &ThrowConfigError<TestError>).IsNull());
}

TEST(ValidateLoaded, TurnsTheTypedOptionErrorIntoTheLoadersError) {
  try {
    ValidateLoaded<TestError>(
        "t.yaml", [] { throw OptionError("camera.hfov_rad", "3", "must be in (0.1, 2.6]"); });
    ADD_FAILURE();
  } catch (const TestError& e) {
    EXPECT_STREQ(e.what(), "t.yaml: camera.hfov_rad: must be in (0.1, 2.6], got 3");
  }
}

TEST(ReadFields, FillsTheTableAndNamesWhatIsWrong) {
  double speed = 1;
  int beams = 0;
  bool fitted = false;
  const std::vector<FieldRef> fields{{"speed", &speed}, {"beams", &beams}, {"fitted", &fitted}};
  ReadFields(Root("{beams: 181, fitted: true}"), fields, Presence::kOptional);
  EXPECT_EQ(speed, 1);  // left out: kept
  EXPECT_EQ(beams, 181);
  EXPECT_TRUE(fitted);
  EXPECT_THROW(ReadFields(Root("{beams: 181, fitted: true}"), fields, Presence::kRequired),
               TestError);  // speed missing
  EXPECT_THROW(ReadFields(Root("{spede: 1}"), fields, Presence::kOptional), TestError);
}

}  // namespace
}  // namespace overwatch::util
