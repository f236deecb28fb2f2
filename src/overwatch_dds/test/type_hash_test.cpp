// Jazzy's endpoint type hashes on the wire: a plain participant of each vendor (no overwatch
// code) reads the USER_DATA of our endpoints from its built-in discovery (DCPSPublication /
// DCPSSubscription) and finds "typehash=<the generated hash>;" on each: typed writers and
// readers, raw ones, and the ros_discovery_info writer. Every pair of vendors, domains 65-66
// (ours: the overwatch participant's vendor; the plain one is each vendor in turn).
#include <dds/dds.h>

#include <chrono>
#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <gtest/gtest.h>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "overwatch/dds/raw.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/ros_graph.hpp"
#include "overwatch/dds/type_hash.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/msgs/ros2msg.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

constexpr int kDomainBase = 65;  // + 0: our Fast DDS endpoints, + 1: our Cyclone ones

// USER_DATA by "W <topic>" / "R <topic>", as a plain participant discovered it.
class SeenUserData {
 public:
  void Add(const std::string& key, std::string text) {
    std::lock_guard<std::mutex> lock(mutex_);
    seen_[key] = std::move(text);
    changed_.notify_all();
  }
  // What was seen for every key, once each key was seen or the timeout passed.
  std::map<std::string, std::string> WaitFor(const std::vector<std::string>& keys,
                                             Duration timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [&] {
      for (const auto& k : keys) {
        if (seen_.count(k) == 0) return false;
      }
      return true;
    });
    return seen_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, std::string> seen_;
};

class FastListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit FastListener(SeenUserData& seen) : seen_(seen) {}
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    const auto& d = info.info.m_qos.m_userData.data_vec();
    seen_.Add("W " + info.info.topicName().to_string(), std::string(d.begin(), d.end()));
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    const auto& d = info.info.m_qos.m_userData.data_vec();
    seen_.Add("R " + info.info.topicName().to_string(), std::string(d.begin(), d.end()));
  }

 private:
  SeenUserData& seen_;
};

// A plain Fast DDS participant (loopback profile) that records discovered endpoints.
class PlainFast {
 public:
  PlainFast(int domain, SeenUserData& seen) : listener_(seen) {
    namespace fdds = eprosima::fastdds::dds;
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_XML_profiles_file(ConfigFile(Vendor::kFastDds));
    fdds::DomainParticipantQos qos;
    factory->get_participant_qos_from_profile("overwatch_participant", qos);
    participant_ = factory->create_participant(domain, qos, &listener_);
  }
  ~PlainFast() {
    auto* factory = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
    participant_->set_listener(nullptr);
    factory->delete_participant(participant_);
  }
  bool ok() const { return participant_ != nullptr; }
  void Poll() {}

 private:
  FastListener listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
};

// A plain Cyclone participant reading DCPSPublication / DCPSSubscription, on the loopback
// config (the domain is created from it here unless an overwatch participant did already).
class PlainCyclone {
 public:
  PlainCyclone(int domain, SeenUserData& seen) : seen_(seen) {
    const std::string uri = "file://" + ConfigFile(Vendor::kCycloneDds);
    const dds_entity_t created = dds_create_domain(static_cast<dds_domainid_t>(domain), uri.c_str());
    if (created > 0) domain_ = created;
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    if (participant_ <= 0) return;
    publications_ = dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
    subscriptions_ = dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  }
  ~PlainCyclone() {
    dds_delete(participant_);
    if (domain_ > 0) dds_delete(domain_);
  }
  bool ok() const { return participant_ > 0 && publications_ > 0 && subscriptions_ > 0; }
  void Poll() {
    Drain(publications_, "W ");
    Drain(subscriptions_, "R ");
  }

 private:
  void Drain(dds_entity_t reader, const std::string& prefix) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_take(reader, samples, infos, 16, 16);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      void* data = nullptr;
      size_t size = 0;
      std::string text;
      if (dds_qget_userdata(e->qos, &data, &size) && data != nullptr) {
        text.assign(static_cast<const char*>(data), size);
      }
      dds_free(data);
      seen_.Add(prefix + e->topic_name, text);
    }
    if (n > 0) dds_return_loan(reader, samples, n);
  }

  SeenUserData& seen_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t publications_ = 0;
  dds_entity_t subscriptions_ = 0;
};

std::string Expected(std::string_view hash) { return "typehash=" + std::string(hash) + ";"; }

template <class Plain>
void ExpectHashesSeenBy(Vendor ours, int domain) {
  const Participant participant(Options(ours, domain, "hash/ours"));
  const Writer<msgs::Twist> twist(participant, "rt/hash/cmd_vel", QosProfile::Commands(milliseconds(500)));
  const Reader<msgs::Odometry> odom(participant, "rt/hash/odom", QosProfile::SensorData());
  const RawWriter raw(participant, "rt/hash/raw_image", "sensor_msgs::msg::dds_::Image_",
                      QosProfile::SensorData(), {}, std::string(msgs::Ros2Msg<msgs::Image>::kTypeHash));
  const RawReader unhashed(participant, "rt/hash/unknown", "unknown_msgs::msg::dds_::Thing_",
                           QosProfile::SensorData());
  SeenUserData seen;
  Plain plain(domain, seen);
  ASSERT_TRUE(plain.ok());
  const std::vector<std::string> keys{"W rt/hash/cmd_vel", "R rt/hash/odom", "W rt/hash/raw_image",
                                      "R rt/hash/unknown", std::string("W ") + kRosDiscoveryTopic};
  std::map<std::string, std::string> got;
  const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
  do {
    plain.Poll();
    got = seen.WaitFor(keys, milliseconds(100));
  } while (got.size() < keys.size() && std::chrono::steady_clock::now() < deadline);
  EXPECT_EQ(got["W rt/hash/cmd_vel"], Expected(msgs::Ros2Msg<msgs::Twist>::kTypeHash));
  EXPECT_EQ(got["R rt/hash/odom"], Expected(msgs::Ros2Msg<msgs::Odometry>::kTypeHash));
  EXPECT_EQ(got["W rt/hash/raw_image"], Expected(msgs::Ros2Msg<msgs::Image>::kTypeHash));
  EXPECT_EQ(got.count("R rt/hash/unknown"), 1u);
  EXPECT_EQ(got["R rt/hash/unknown"], "");  // a raw endpoint given no hash announces none
  EXPECT_EQ(got[std::string("W ") + kRosDiscoveryTopic], Expected(kParticipantEntitiesInfoTypeHash));
}

TEST(TypeHashOnTheWire, OurFastDdsEndpointsSeenByPlainCyclone) {
  ExpectHashesSeenBy<PlainCyclone>(Vendor::kFastDds, kDomainBase);
}
TEST(TypeHashOnTheWire, OurFastDdsEndpointsSeenByPlainFastDds) {
  ExpectHashesSeenBy<PlainFast>(Vendor::kFastDds, kDomainBase);
}
TEST(TypeHashOnTheWire, OurCycloneEndpointsSeenByPlainFastDds) {
  ExpectHashesSeenBy<PlainFast>(Vendor::kCycloneDds, kDomainBase + 1);
}
TEST(TypeHashOnTheWire, OurCycloneEndpointsSeenByPlainCyclone) {
  ExpectHashesSeenBy<PlainCyclone>(Vendor::kCycloneDds, kDomainBase + 1);
}

}  // namespace
}  // namespace overwatch::dds::test
