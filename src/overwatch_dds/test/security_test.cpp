// DDS-Security with real participants of both vendors, on a keystore made by
// deploy/keystore.sh (team r4, r5): enclaves that are granted a topic exchange on it; a
// participant without certificates gets nothing and reaches nobody; an enclave may not create
// a writer on a topic it is not granted (r5 on r4's cmd_vel, the read-only tools anywhere).
// Domains 215 (Fast DDS), 216 (Cyclone DDS), 217 (the two vendors together).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/security.hpp"
#include "overwatch/dds/topics.hpp"
#include "security_test_support.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

constexpr int kSecureFastDds = 215;
constexpr int kSecureCyclone = 216;
constexpr int kSecureMixed = 217;

// Writes a message every 20 ms for `duration`; returns how many the reader took.
int CountDelivered(Writer<msgs::RobotMessage>& writer, Reader<msgs::RobotMessage>& reader,
                   std::chrono::milliseconds duration) {
  int taken = 0;
  const auto end = std::chrono::steady_clock::now() + duration;
  std::uint32_t number = 0;
  while (std::chrono::steady_clock::now() < end) {
    writer.Write(msgs::RobotMessage{"r4", "MOVING", 0, ++number});
    std::this_thread::sleep_for(milliseconds(20));  // pacing of the writer
    taken += static_cast<int>(reader.Take().size());
  }
  return taken;
}

// The bridge's camera stream reaches the behavior, never an outsider.
void ExpectImagesOnlyToTheGranted(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  const TestKeystore& keystore = TestKeystore::Shared();
  const Participant bridge(keystore.Options(writer_vendor, domain, "/r4/bridge"));
  const Participant behavior(keystore.Options(reader_vendor, domain, "/r4/behavior"));
  const Participant outsider(Options(reader_vendor, domain, "outsider"));
  const std::string topic = topics::CameraImage("r4", topics::CameraSide::kLeft);
  Writer<msgs::Image> camera(bridge, topic, QosProfile::Images());
  Reader<msgs::Image> eyes(behavior, topic, QosProfile::Images());
  Reader<msgs::Image> eavesdropper(outsider, topic, QosProfile::Images());
  std::mt19937 rng(7);
  const msgs::Image frame = MakeImage(rng, 160, 120);
  ASSERT_TRUE(camera.WaitForReaders(1, kMatchTimeout));
  int seen = 0, stolen = 0;
  const auto until = std::chrono::steady_clock::now() + seconds(3);
  while (std::chrono::steady_clock::now() < until) {
    camera.Write(frame);
    std::this_thread::sleep_for(milliseconds(50));  // 20 Hz, the camera's pace
    seen += static_cast<int>(eyes.Take().size());
    stolen += static_cast<int>(eavesdropper.Take().size());
  }
  EXPECT_GT(seen, 20) << "of ~60 frames";
  EXPECT_EQ(stolen, 0);
  EXPECT_EQ(eavesdropper.events().counts().matched, 0);
}

void ExpectEnforced(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  const TestKeystore& keystore = TestKeystore::Shared();
  const Participant r4_behavior(keystore.Options(writer_vendor, domain, "/r4/behavior"));
  const Participant r5_behavior(keystore.Options(reader_vendor, domain, "/r5/behavior"));
  const Participant outsider(Options(reader_vendor, domain, "outsider"));  // no certificates

  // Granted: r4's behavior publishes rt/r4/message, r5's subscribes to it.
  const std::string line = topics::Message("r4");
  const QosProfile qos = QosProfile::Messages().WithReliability(Reliability::kReliable);
  Writer<msgs::RobotMessage> writer(r4_behavior, line, qos);
  Reader<msgs::RobotMessage> teammate(r5_behavior, line, qos);
  Reader<msgs::RobotMessage> eavesdropper(outsider, line, qos);
  ASSERT_TRUE(writer.WaitForReaders(1, kMatchTimeout)) << "the secure pair never matched";
  ASSERT_TRUE(teammate.WaitForWriters(1, kMatchTimeout));
  const int delivered = CountDelivered(writer, teammate, milliseconds(3000));
  EXPECT_GT(delivered, 50) << "the granted reader should get most of ~150 messages";
  // The outsider was there the whole time and got nothing, not even a match.
  EXPECT_EQ(eavesdropper.Take().size(), 0u);
  EXPECT_EQ(eavesdropper.events().counts().matched, 0);
  EXPECT_EQ(writer.events().counts().matched, 1) << "only the teammate matched";

  // Not granted: r5 may not publish r4's commands, the tools may not publish at all.
  EXPECT_THROW(Writer<msgs::Twist>(r5_behavior, topics::CmdVel("r4"), QosProfile::Commands()),
               EntityError);
  const Participant tools(keystore.Options(reader_vendor, domain, "/tools/cli"));
  EXPECT_THROW(Writer<msgs::Twist>(tools, topics::CmdVel("r4"), QosProfile::Commands()),
               EntityError);
  // ... and an outsider's commands never reach r4's bridge.
  const Participant r4_bridge(keystore.Options(writer_vendor, domain, "/r4/bridge"));
  Reader<msgs::Twist> base(r4_bridge, topics::CmdVel("r4"), QosProfile::Commands());
  Writer<msgs::Twist> intruder(outsider, topics::CmdVel("r4"), QosProfile::Commands());
  const auto until = std::chrono::steady_clock::now() + seconds(2);
  int commands = 0;
  while (std::chrono::steady_clock::now() < until) {
    intruder.Write(msgs::Twist{msgs::Vector3{1.0, 0, 0}, msgs::Vector3{}});
    if (base.WaitForData(milliseconds(20))) commands += static_cast<int>(base.Take().size());
  }
  EXPECT_EQ(commands, 0);
  EXPECT_EQ(base.events().counts().matched, 0);
  ExpectImagesOnlyToTheGranted(writer_vendor, reader_vendor, domain);
  std::printf("[ figures  ] %s -> %s: %d delivered to the granted reader, 0 to the outsider\n",
              std::string(to_string(writer_vendor)).c_str(),
              std::string(to_string(reader_vendor)).c_str(), delivered);
}

TEST(Security, FastDdsEnforcesTheKeystore) {
  ExpectEnforced(Vendor::kFastDds, Vendor::kFastDds, kSecureFastDds);
}

TEST(Security, CycloneEnforcesTheKeystore) {
  ExpectEnforced(Vendor::kCycloneDds, Vendor::kCycloneDds, kSecureCyclone);
}

// A keystore file that is missing is named before any vendor is asked.
TEST(Security, MissingFileIsNamed) {
  const TestKeystore& keystore = TestKeystore::Shared();
  ParticipantOptions o = keystore.Options(Vendor::kFastDds, kSecureFastDds, "/r4/behavior");
  o.security.permissions = o.security.permissions.parent_path() / "nope.p7s";
  try {
    const Participant p(o);
    FAIL() << "created";
  } catch (const SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.p7s: no such file"), std::string::npos) << e.what();
  }
}

// ROS 2's variables; each case restores the environment it found.
class SecurityEnvironment : public ::testing::Test {
 protected:
  void Set(const char* name, const char* value) {
    if (saved_.count(name) == 0) {
      const char* old = std::getenv(name);
      saved_[name] = old ? std::optional<std::string>(old) : std::nullopt;
    }
    if (value) setenv(name, value, 1); else unsetenv(name);
  }
  void TearDown() override {
    for (const auto& [name, value] : saved_) {
      if (value) setenv(name.c_str(), value->c_str(), 1); else unsetenv(name.c_str());
    }
  }
  std::string ErrorOf() {
    try {
      SecurityOptions::FromEnvironment();
    } catch (const SecurityError& e) {
      return e.what();
    }
    return "";
  }

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

TEST_F(SecurityEnvironment, OffUnlessEnabled) {
  Set(kSecurityEnableEnvVar, nullptr);
  Set(kSecurityKeystoreEnvVar, "/nonexistent");
  EXPECT_FALSE(SecurityOptions::FromEnvironment().enabled);
  Set(kSecurityEnableEnvVar, "false");
  EXPECT_FALSE(SecurityOptions::FromEnvironment().enabled);
  Set(kSecurityEnableEnvVar, "yes");
  EXPECT_EQ(ErrorOf(), "ROS_SECURITY_ENABLE='yes': allowed true, false");
}

TEST_F(SecurityEnvironment, EnforceNeedsTheEnclave) {
  const TestKeystore& keystore = TestKeystore::Shared();
  Set(kSecurityEnableEnvVar, "true");
  Set(kSecurityStrategyEnvVar, nullptr);  // Enforce by default
  Set(kSecurityKeystoreEnvVar, keystore.dir().c_str());
  Set(kSecurityEnclaveEnvVar, "/r4/behavior");
  const SecurityOptions o = SecurityOptions::FromEnvironment();
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.permissions, keystore.dir() / "enclaves/r4/behavior/permissions.p7s");
  EXPECT_NO_THROW(o.Validate());
  Set(kSecurityEnclaveEnvVar, "/r9/behavior");
  EXPECT_NE(ErrorOf().find("enclaves/r9/behavior: no such enclave directory"), std::string::npos)
      << ErrorOf();
  Set(kSecurityEnclaveEnvVar, "r4/behavior");
  EXPECT_NE(ErrorOf().find("expected an absolute enclave name"), std::string::npos) << ErrorOf();
  Set(kSecurityEnclaveEnvVar, "/r4/../../etc");
  EXPECT_NE(ErrorOf().find("expected an absolute enclave name"), std::string::npos) << ErrorOf();
  Set(kSecurityEnclaveEnvVar, nullptr);
  EXPECT_EQ(ErrorOf().rfind("ROS_SECURITY_ENCLAVE is not set", 0), 0u) << ErrorOf();
  Set(kSecurityStrategyEnvVar, "enforce");
  EXPECT_EQ(ErrorOf(), "ROS_SECURITY_STRATEGY='enforce': allowed Enforce, Permissive");
}

TEST_F(SecurityEnvironment, PermissiveRunsPlainWithoutTheEnclave) {
  Set(kSecurityEnableEnvVar, "true");
  Set(kSecurityStrategyEnvVar, "Permissive");
  Set(kSecurityKeystoreEnvVar, TestKeystore::Shared().dir().c_str());
  Set(kSecurityEnclaveEnvVar, "/r9/behavior");
  EXPECT_FALSE(SecurityOptions::FromEnvironment().enabled);
  Set(kSecurityEnclaveEnvVar, "/r5/bridge");
  EXPECT_TRUE(SecurityOptions::FromEnvironment().enabled);
}

}  // namespace
}  // namespace overwatch::dds::test
