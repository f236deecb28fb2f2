// DDS-Security with real participants of both vendors, on a keystore made by
// deploy/keystore.sh (team r4, r5): enclaves that are granted a topic exchange on it; a
// participant without certificates gets nothing and reaches nobody; an enclave may not create
// a writer on a topic it is not granted (r5 on r4's cmd_vel, the read-only tools anywhere).
// Domains 215 (Fast DDS), 216 (Cyclone DDS), 217 (the two vendors together).
#include <gtest/gtest.h>

#include <algorithm>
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
#include "peer_process.hpp"
#include "security_test_support.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

constexpr int kSecureFastDds = 215;
constexpr int kSecureCyclone = 216;
constexpr int kSecureMixed = 217;

// A participant without certificates in this process. Cyclone's domain in a process takes its
// security from its first participant, so a plain Cyclone participant cannot sit beside secure
// ones: next to Cyclone the in-process outsider is Fast DDS (a plain Cyclone outsider runs as
// a process, OutsiderProcess).
Vendor InProcessOutsider(Vendor secure) {
  return secure == Vendor::kCycloneDds ? Vendor::kFastDds : secure;
}

// A plain overwatch_dds_peer of `vendor` subscribed to `topic` for timeout_s.
std::unique_ptr<PeerProcess> OutsiderProcess(Vendor vendor, int domain, const std::string& topic,
                                             int timeout_s) {
  return std::make_unique<PeerProcess>(
      std::vector<std::string>{"subscribe", "--domain", std::to_string(domain), "--topic", topic,
                               "--count", "1", "--timeout", std::to_string(timeout_s)},
      std::map<std::string, std::string>{{kVendorEnvVar, std::string(to_string(vendor))},
                                         {kConfigEnvVar, ConfigFile(vendor)}});
}

// The outsider process got nothing: it timed out (exit 1) with no "received" line.
void ExpectNothingReceived(PeerProcess& peer) {
  bool received = false;
  while (auto line = peer.ReadLine(milliseconds(100))) {
    received = received || line->rfind("received", 0) == 0;
  }
  const PeerResult r = peer.Wait(seconds(20));
  EXPECT_FALSE(received);
  EXPECT_EQ(r.exit_code, 1) << r.stderr_text;
}

// A secure overwatch_dds_peer of `vendor` as `enclave`, subscribed to `topic` until `count`
// distinct messages arrived (exit 0) or timeout_s passed (exit 1).
std::unique_ptr<PeerProcess> TeammateProcess(Vendor vendor, int domain, const std::string& enclave,
                                             const std::string& topic, int count) {
  return std::make_unique<PeerProcess>(
      std::vector<std::string>{"subscribe", "--domain", std::to_string(domain), "--topic", topic,
                               "--count", std::to_string(count), "--timeout", "30"},
      std::map<std::string, std::string>{
          {kVendorEnvVar, std::string(to_string(vendor))}, {kConfigEnvVar, ConfigFile(vendor)},
          {kSecurityEnableEnvVar, "true"}, {kSecurityStrategyEnvVar, "Enforce"},
          {kSecurityKeystoreEnvVar, TestKeystore::Shared().dir().string()},
          {kSecurityEnclaveEnvVar, enclave}});
}

// r4's behavior writes its message line: r5's behavior (another process) gets it; outsiders,
// one in this process and one a process of the reader's vendor, get nothing.
void ExpectMessagesOnlyToTheTeammate(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  const TestKeystore& keystore = TestKeystore::Shared();
  const Participant r4_behavior(keystore.Options(writer_vendor, domain, "/r4/behavior"));
  const Participant outsider(Options(InProcessOutsider(writer_vendor), domain, "outsider"));
  const std::string line = topics::Message("r4");
  const QosProfile qos = QosProfile::Messages().WithReliability(Reliability::kReliable);
  Writer<msgs::RobotMessage> writer(r4_behavior, line, qos);
  Reader<msgs::RobotMessage> eavesdropper(outsider, line, qos);
  const auto outsider_process = OutsiderProcess(reader_vendor, domain, line, 10);
  const auto teammate = TeammateProcess(reader_vendor, domain, "/r5/behavior", line, 20);
  ASSERT_TRUE(writer.WaitForReaders(1, seconds(20))) << "the secure pair never matched";
  std::uint32_t number = 0;
  int received = 0;     // the teammate's "received <number> <text>" lines
  int most_matched = 0;  // readers matched to the writer, at most, while it wrote
  const auto until = std::chrono::steady_clock::now() + seconds(15);
  while (received < 20 && std::chrono::steady_clock::now() < until) {
    writer.Write(msgs::RobotMessage{"r4", "MOVING", 0, ++number});
    most_matched = std::max(most_matched, writer.events().counts().matched);
    while (auto l = teammate->ReadLine(milliseconds(20))) received += l->rfind("received", 0) == 0;
  }
  ASSERT_GE(received, 20) << "the teammate got " << received << " of " << number;
  const PeerResult done = teammate->Wait(seconds(10));
  EXPECT_EQ(done.exit_code, 0) << done.stderr_text;
  EXPECT_EQ(eavesdropper.Take().size(), 0u);
  EXPECT_EQ(eavesdropper.events().counts().matched, 0);
  EXPECT_EQ(most_matched, 1) << "only the teammate matched";
  ExpectNothingReceived(*outsider_process);
  std::printf("[ figures  ] %s -> %s: 20 delivered to the teammate after %u written, 0 to the "
              "outsiders\n", std::string(to_string(writer_vendor)).c_str(),
              std::string(to_string(reader_vendor)).c_str(), number);
}

// r4's bridge writes camera frames: an outsider gets none. Fast DDS can hold several enclaves
// in one process, so there r4's behavior reads them too (the control); for Cyclone the e2e
// mission is the control (the behaviors see the beacon).
void ExpectImagesOnlyToTheGranted(Vendor vendor, int domain) {
  const TestKeystore& keystore = TestKeystore::Shared();
  const Participant bridge(keystore.Options(vendor, domain, "/r4/bridge"));
  const Participant outsider(Options(InProcessOutsider(vendor), domain, "outsider"));
  const std::string topic = topics::CameraImage("r4", topics::CameraSide::kLeft);
  Writer<msgs::Image> camera(bridge, topic, QosProfile::Images());
  Reader<msgs::Image> eavesdropper(outsider, topic, QosProfile::Images());
  std::optional<Participant> behavior;
  std::optional<Reader<msgs::Image>> eyes;
  if (vendor == Vendor::kFastDds) {
    behavior.emplace(keystore.Options(vendor, domain, "/r4/behavior"));
    eyes.emplace(*behavior, topic, QosProfile::Images());
    ASSERT_TRUE(camera.WaitForReaders(1, kMatchTimeout));
  }
  std::mt19937 rng(7);
  const msgs::Image frame = MakeImage(rng, 160, 120);
  int seen = 0, stolen = 0;
  const auto until = std::chrono::steady_clock::now() + seconds(3);
  while (std::chrono::steady_clock::now() < until) {
    camera.Write(frame);
    std::this_thread::sleep_for(milliseconds(50));  // 20 Hz, the camera's pace
    if (eyes) seen += static_cast<int>(eyes->Take().size());
    stolen += static_cast<int>(eavesdropper.Take().size());
  }
  if (eyes) {
    EXPECT_GT(seen, 20) << "of ~60 frames";
  }
  EXPECT_EQ(stolen, 0);
  EXPECT_EQ(eavesdropper.events().counts().matched, 0);
}

// Each refusal with the enclave alone in its domain (Cyclone applies the first participant's
// permissions to the domain of a process).
void ExpectRefusals(Vendor vendor, int domain) {
  const TestKeystore& keystore = TestKeystore::Shared();
  {
    const Participant r5_behavior(keystore.Options(vendor, domain, "/r5/behavior"));
    EXPECT_THROW(Writer<msgs::Twist>(r5_behavior, topics::CmdVel("r4"), QosProfile::Commands()),
                 EntityError) << "r5 may not command r4";
    EXPECT_NO_THROW(Writer<msgs::Twist>(r5_behavior, topics::CmdVel("r5"), QosProfile::Commands()));
  }
  {
    const Participant tools(keystore.Options(vendor, domain, "/tools/cli"));
    EXPECT_THROW(Writer<msgs::Twist>(tools, topics::CmdVel("r4"), QosProfile::Commands()),
                 EntityError) << "the tools are read-only";
    EXPECT_NO_THROW(Reader<msgs::Twist>(tools, topics::CmdVel("r4"), QosProfile::Commands()));
  }
  {  // An outsider's commands never reach r4's bridge.
    const Participant r4_bridge(keystore.Options(vendor, domain, "/r4/bridge"));
    const Participant outsider(Options(InProcessOutsider(vendor), domain, "outsider"));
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
  }
}

void ExpectEnforced(Vendor vendor, int domain) {
  ExpectRefusals(vendor, domain);
  ExpectImagesOnlyToTheGranted(vendor, domain);
  ExpectMessagesOnlyToTheTeammate(vendor, vendor, domain);
}

TEST(Security, FastDdsEnforcesTheKeystore) {
  ExpectEnforced(Vendor::kFastDds, kSecureFastDds);
}

TEST(Security, CycloneEnforcesTheKeystore) {
  ExpectEnforced(Vendor::kCycloneDds, kSecureCyclone);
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
