// Discovery on both vendors: participants (GUID, vendor, name, USER_DATA), publications and
// subscriptions (topic, type, QoS) of the other vendor's and plain DDS participants, with
// new and gone events; and incompatible pairs flagged by CheckCompatibility as the vendor does.
#include <dds/dds.h>

#include <atomic>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <gtest/gtest.h>

#include "overwatch/dds/discovery.hpp"
#include "raw_test_support.hpp"

namespace overwatch::dds::test {
namespace {

const std::vector<std::uint8_t> kEnclave{'e', 'n', 'c', 'l', 'a', 'v', 'e', '=', '/', ';'};

// A plain Fast DDS participant with ROS 2's USER_DATA, as a ROS 2 node's participant has
// (on the loopback profile).
class PlainFastParticipant {
 public:
  PlainFastParticipant(int domain, const std::string& name) {
    namespace fdds = eprosima::fastdds::dds;
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_XML_profiles_file(ConfigFile(Vendor::kFastDds));
    fdds::DomainParticipantQos qos;
    factory->get_participant_qos_from_profile("overwatch_participant", qos);
    qos.name(name);
    qos.user_data().data_vec(kEnclave);
    participant_ = factory->create_participant(domain, qos);
  }
  ~PlainFastParticipant() {
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  bool ok() const { return participant_ != nullptr; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
};

// A plain Cyclone participant with ROS 2's USER_DATA; joins the domain an overwatch
// Participant created (with the loopback config), so create one of those first.
class PlainCycloneParticipant {
 public:
  PlainCycloneParticipant(int domain, const std::string& name) {
    dds_qos_t* qos = dds_create_qos();
    dds_qset_entity_name(qos, name.c_str());
    dds_qset_userdata(qos, kEnclave.data(), kEnclave.size());
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), qos, nullptr);
    dds_delete_qos(qos);
  }
  ~PlainCycloneParticipant() { dds_delete(participant_); }
  bool ok() const { return participant_ > 0; }

 private:
  dds_entity_t participant_ = 0;
};

const ParticipantInfo* Named(const DiscoverySnapshot& s, const std::string& name) {
  for (const auto& p : s.participants) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const EndpointInfo* OnTopic(const std::vector<EndpointInfo>& endpoints, const std::string& topic) {
  for (const auto& e : endpoints) {
    if (e.topic == topic) return &e;
  }
  return nullptr;
}

class DiscoveryTest : public ::testing::TestWithParam<Vendor> {};

TEST_P(DiscoveryTest, SeesBothVendorsAndPlainParticipantsComeAndGo) {
  const Vendor vendor = GetParam();
  const int domain = kDiscoveryBase + (vendor == Vendor::kFastDds ? 0 : 1);
  std::atomic<int> writers_gone{0};
  std::atomic<int> participants_new{0};
  DiscoveryCallbacks callbacks;
  callbacks.on_participant = [&](DiscoveryChange c, const ParticipantInfo&) {
    if (c == DiscoveryChange::kNew) ++participants_new;
  };
  callbacks.on_endpoint = [&](DiscoveryChange c, const EndpointInfo& e) {
    if (c == DiscoveryChange::kGone && e.kind == EntityKind::kWriter) ++writers_gone;
  };
  Discovery discovery(Options(vendor, domain, "discovery"), callbacks);

  auto fast = std::make_unique<Participant>(Options(Vendor::kFastDds, domain, "fast_peer"));
  Participant cyclone(Options(Vendor::kCycloneDds, domain, "cyclone_peer"));
  PlainCycloneParticipant ros_cyclone(domain, "ros_cyclone");
  PlainFastParticipant ros_fast(domain, "ros_fast");
  ASSERT_TRUE(ros_cyclone.ok() && ros_fast.ok());
  auto writer = std::make_unique<Writer<msgs::Twist>>(*fast, "rt/r4/cmd_vel",
                                                     QosProfile::Commands(std::chrono::milliseconds(200)));
  RawReader reader(cyclone, "rt/r4/cmd_vel", "geometry_msgs::msg::dds_::Twist_", QosProfile::SensorData());

  ASSERT_TRUE(discovery.WaitFor([](const DiscoverySnapshot& s) {
    return Named(s, "fast_peer") && Named(s, "cyclone_peer") && Named(s, "ros_cyclone") &&
           Named(s, "ros_fast") && OnTopic(s.writers, "rt/r4/cmd_vel") && OnTopic(s.readers, "rt/r4/cmd_vel");
  }, kMatchTimeout)) << "discovered: " << discovery.Snapshot().participants.size() << " participants";

  const DiscoverySnapshot s = discovery.Snapshot();
  EXPECT_EQ(Named(s, "fast_peer")->vendor_id, 0x010f);
  EXPECT_EQ(Named(s, "ros_fast")->user_data, kEnclave);
  EXPECT_EQ(Named(s, "ros_cyclone")->user_data, kEnclave);
  EXPECT_EQ(Named(s, "cyclone_peer")->vendor_id, 0x0110);  // Cyclone backend: from the prefix
  EXPECT_EQ(Named(s, "ros_cyclone")->vendor_id, 0x0110);
  for (const auto& p : s.participants) EXPECT_FALSE(p.guid == discovery.self());
  EXPECT_GE(participants_new.load(), 4);

  const EndpointInfo& w = *OnTopic(s.writers, "rt/r4/cmd_vel");
  EXPECT_EQ(w.type_name, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_TRUE(w.participant == Named(s, "fast_peer")->guid);
  EXPECT_EQ(w.qos.reliability, Reliability::kReliable);
  EXPECT_EQ(w.qos.durability, DurabilityKind::kVolatile);
  EXPECT_EQ(w.qos.deadline, Duration(std::chrono::milliseconds(200)));
  EXPECT_EQ(w.qos.liveliness, LivelinessKind::kAutomatic);
  EXPECT_EQ(w.qos.liveliness_lease, Duration(kCommandLivelinessLease));
  EXPECT_EQ(w.qos.ownership, OwnershipKind::kShared);
  const EndpointInfo& r = *OnTopic(s.readers, "rt/r4/cmd_vel");
  EXPECT_EQ(r.qos.reliability, Reliability::kBestEffort);
  EXPECT_FALSE(r.qos.deadline);
  EXPECT_TRUE(r.participant == Named(s, "cyclone_peer")->guid);
  EXPECT_TRUE(CheckCompatibility(w.qos, r.qos).empty());

  writer.reset();
  EXPECT_TRUE(discovery.WaitFor([](const DiscoverySnapshot& now) {
    return OnTopic(now.writers, "rt/r4/cmd_vel") == nullptr;
  }, kMatchTimeout));
  EXPECT_GE(writers_gone.load(), 1);
  fast.reset();
  EXPECT_TRUE(discovery.WaitFor([](const DiscoverySnapshot& now) {
    return Named(now, "fast_peer") == nullptr;
  }, kMatchTimeout));
}

INSTANTIATE_TEST_SUITE_P(Vendors, DiscoveryTest,
                         ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(DiscoveryIncompatible, CheckCompatibilityNamesThePolicyTheVendorReports) {
  const int domain = kDiscoveryIncompatible;
  Discovery discovery(Options(Vendor::kCycloneDds, domain, "discovery"));
  Participant fast(Options(Vendor::kFastDds, domain, "fast_peer"));
  Participant cyclone(Options(Vendor::kCycloneDds, domain, "cyclone_peer"));
  Writer<msgs::Twist> writer(fast, "rt/r4/cmd_vel", QosProfile::SensorData());  // best effort
  Reader<msgs::Twist> reader(cyclone, "rt/r4/cmd_vel", QosProfile::Commands());  // reliable, deadline

  ASSERT_TRUE(discovery.WaitFor([](const DiscoverySnapshot& s) {
    return OnTopic(s.writers, "rt/r4/cmd_vel") && OnTopic(s.readers, "rt/r4/cmd_vel");
  }, kMatchTimeout));
  const DiscoverySnapshot s = discovery.Snapshot();
  const auto problems = CheckCompatibility(OnTopic(s.writers, "rt/r4/cmd_vel")->qos,
                                           OnTopic(s.readers, "rt/r4/cmd_vel")->qos);
  ASSERT_EQ(problems.size(), 3u);  // reliability, deadline, liveliness lease
  EXPECT_EQ(problems[0].policy, QosPolicy::kReliability);
  EXPECT_EQ(problems[1].policy, QosPolicy::kDeadline);
  EXPECT_EQ(problems[2].policy, QosPolicy::kLiveliness);
  // The vendor agrees on the first policy it reports.
  ASSERT_TRUE(reader.events().WaitFor([](const EventCounts& c) { return c.incompatible_qos_total > 0; },
                                      kMatchTimeout));
  const QosPolicy reported = reader.events().counts().last_incompatible_policy;
  EXPECT_TRUE(reported == QosPolicy::kReliability || reported == QosPolicy::kDeadline ||
              reported == QosPolicy::kLiveliness) << to_string(reported);
}

}  // namespace
}  // namespace overwatch::dds::test
