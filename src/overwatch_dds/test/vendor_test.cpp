// Vendor choice from OVERWATCH_DDS, participant options and topic names.
#include <cstdlib>

#include <gtest/gtest.h>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/vendor.hpp"

namespace overwatch::dds {
namespace {

// Sets OVERWATCH_DDS for one test and restores it.
class VendorEnv {
 public:
  explicit VendorEnv(const char* value) {
    if (const char* old = std::getenv(kVendorEnvVar)) saved_ = old;
    if (value) {
      setenv(kVendorEnvVar, value, 1);
    } else {
      unsetenv(kVendorEnvVar);
    }
  }
  ~VendorEnv() {
    if (saved_) {
      setenv(kVendorEnvVar, saved_->c_str(), 1);
    } else {
      unsetenv(kVendorEnvVar);
    }
  }

 private:
  std::optional<std::string> saved_;
};

TEST(Vendor, NamesRoundTrip) {
  for (Vendor v : {Vendor::kFastDds, Vendor::kCycloneDds}) EXPECT_EQ(ParseVendor(to_string(v)), v);
  EXPECT_FALSE(ParseVendor("FastDDS").has_value());
  EXPECT_FALSE(ParseVendor("").has_value());
}

TEST(Vendor, EnvironmentDefaultsToFastDds) {
  VendorEnv env(nullptr);
  EXPECT_EQ(VendorFromEnvironment(), Vendor::kFastDds);
  VendorEnv empty("");
  EXPECT_EQ(VendorFromEnvironment(), Vendor::kFastDds);
}

TEST(Vendor, EnvironmentSelectsCyclone) {
  VendorEnv env("cyclonedds");
  EXPECT_EQ(VendorFromEnvironment(), Vendor::kCycloneDds);
  EXPECT_EQ(ParticipantOptions::FromEnvironment(7, "x").vendor, Vendor::kCycloneDds);
}

TEST(Vendor, UnknownVendorIsAOneLineErrorNamingVariableAndValue) {
  VendorEnv env("opendds");
  try {
    VendorFromEnvironment();
    FAIL() << "no exception";
  } catch (const UnknownVendorError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("OVERWATCH_DDS"), std::string::npos);
    EXPECT_NE(what.find("opendds"), std::string::npos);
    EXPECT_NE(what.find("fastdds, cyclonedds"), std::string::npos);
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(ParticipantOptions, ValidateRejectsBadDomainAndName) {
  ParticipantOptions options;
  EXPECT_NO_THROW(options.Validate());
  options.domain_id = 233;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options.domain_id = -1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options.domain_id = 0;
  options.name.clear();
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

TEST(ParticipantOptions, MissingConfigFileIsAConfigError) {
  ParticipantOptions options;
  options.config_file = "/nonexistent/overwatch.xml";
  for (Vendor v : {Vendor::kFastDds, Vendor::kCycloneDds}) {
    options.vendor = v;
    EXPECT_THROW(Participant{options}, ConfigError) << to_string(v);
  }
}

TEST(ParticipantOptions, DefaultConfigIsTheLoopbackFilePerVendor) {
  EXPECT_EQ(DefaultConfigFile(Vendor::kFastDds).filename(), "fastdds_loopback.xml");
  EXPECT_EQ(DefaultConfigFile(Vendor::kCycloneDds).filename(), "cyclonedds_loopback.xml");
}

TEST(Topics, FollowRos2Conventions) {
  using topics::CameraSide;
  EXPECT_EQ(topics::CmdVel("r4"), "rt/r4/cmd_vel");
  EXPECT_EQ(topics::CameraImage("r4", CameraSide::kLeft), "rt/r4/camera/left/image_raw");
  EXPECT_EQ(topics::PanTiltCommand("r5", CameraSide::kRight), "rt/r5/camera/right/pan_tilt/cmd");
  EXPECT_EQ(topics::PanTiltState("r5", CameraSide::kLeft), "rt/r5/camera/left/pan_tilt/state");
  EXPECT_EQ(topics::Sonar("r4"), "rt/r4/sonar");
  EXPECT_EQ(topics::Compass("r4"), "rt/r4/compass");
  EXPECT_EQ(topics::Odometry("r4"), "rt/r4/odom");
  EXPECT_EQ(topics::Scan("r4"), "rt/r4/scan");
  EXPECT_EQ(topics::Message("r4"), "rt/r4/message");
  EXPECT_EQ(topics::kMap, "rt/map");
  EXPECT_EQ(topics::kClock, "rt/clock");
}

TEST(Topics, RejectInvalidRobotNames) {
  for (const char* bad : {"", "R4", "4r", "r 4", "r/4", "r-4"}) {
    EXPECT_FALSE(topics::IsValidRobotName(bad)) << bad;
    EXPECT_THROW(topics::CmdVel(bad), std::invalid_argument) << bad;
  }
  EXPECT_TRUE(topics::IsValidRobotName("r4_b"));
  EXPECT_FALSE(topics::IsValidRobotName(std::string(33, 'r')));
}

}  // namespace
}  // namespace overwatch::dds
