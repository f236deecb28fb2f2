// The raw Cyclone DDS baseline for the round-trip bench: the same exchange as overwatch_dds's,
// written directly against the Cyclone C API and the idlc struct.
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <functional>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <dds/dds.h>

#include "bench_roles.hpp"
#include "overwatch_msgs/msg/RobotMessage.h"

namespace overwatch::dds::bench {

namespace {

using Wire = overwatch_msgs_msg_RobotMessage;

dds_qos_t* MakeQos() {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(qos, 1, xcdr1);
  return qos;
}

// One participant (in its own domain instance) with a writer on `out` and a reader on `in`;
// on_data runs in the reader's listener.
class Endpoints {
 public:
  Endpoints(int domain, const std::string& config, const char* out, const char* in,
            std::function<void(dds_entity_t)> on_data)
      : on_data_(std::move(on_data)), descriptor_(overwatch_msgs_msg_RobotMessage_desc) {
    const std::string uri = "file://" + config;
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain), uri.c_str());
    if (domain_ < 0) throw std::runtime_error(config + ": cannot create the Cyclone domain");
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    descriptor_.m_typename = "overwatch_msgs::msg::dds_::RobotMessage_";
    const dds_entity_t out_topic = dds_create_topic(participant_, &descriptor_, out, nullptr, nullptr);
    const dds_entity_t in_topic = dds_create_topic(participant_, &descriptor_, in, nullptr, nullptr);
    dds_qos_t* qos = MakeQos();
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, [](dds_entity_t r, void* self) {
      static_cast<Endpoints*>(self)->on_data_(r);
    });
    writer_ = dds_create_writer(participant_, out_topic, qos, nullptr);
    reader_ = dds_create_reader(participant_, in_topic, qos, listener);
    dds_delete_listener(listener);
    dds_delete_qos(qos);
  }

  ~Endpoints() { dds_delete(domain_); }

  bool Matched() const {
    dds_publication_matched_status_t pub{};
    dds_subscription_matched_status_t sub{};
    dds_get_publication_matched_status(writer_, &pub);
    dds_get_subscription_matched_status(reader_, &sub);
    return pub.current_count > 0 && sub.current_count > 0;
  }
  dds_entity_t writer() const { return writer_; }
  dds_entity_t reader() const { return reader_; }

 private:
  std::function<void(dds_entity_t)> on_data_;
  dds_topic_descriptor_t descriptor_;  // the idlc one, renamed to the ROS 2 type name
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t writer_ = 0;
  dds_entity_t reader_ = 0;
};

// Calls f for each valid sample taken (loaned) from reader.
template <class F>
void TakeAll(dds_entity_t reader, F f) {
  void* samples[16] = {};
  dds_sample_info_t infos[16];
  int n = 0;
  while ((n = dds_take(reader, samples, infos, 16, 16)) > 0) {
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) f(*static_cast<const Wire*>(samples[i]));
    }
    dds_return_loan(reader, samples, n);
  }
}

class RawPinger : public Pinger {
 public:
  RawPinger(int domain, const std::string& config)
      : endpoints_(domain, config, kPingTopic, kPongTopic, [this](dds_entity_t) {
          {
            std::lock_guard<std::mutex> lock(mutex_);
            ++notifications_;
          }
          cv_.notify_all();
        }) {}

  bool WaitForMatch(Duration timeout) override {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!endpoints_.Matched() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return endpoints_.Matched();
  }

  std::optional<Duration> RoundTrip(std::uint32_t number, Duration timeout) override {
    const auto start = std::chrono::steady_clock::now();
    Wire ping{};
    std::strcpy(ping.sender, "bench");
    std::strcpy(ping.text, "PING");
    ping.number = number;
    dds_write(endpoints_.writer(), &ping);
    while (std::chrono::steady_clock::now() - start < timeout) {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::milliseconds(10), [&] { return notifications_ > seen_; });
      seen_ = notifications_;
      lock.unlock();
      bool got = false;
      TakeAll(endpoints_.reader(), [&](const Wire& pong) { got = got || pong.number == number; });
      if (got) return std::chrono::steady_clock::now() - start;
    }
    return std::nullopt;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t notifications_ = 0;
  std::uint64_t seen_ = 0;
  Endpoints endpoints_;  // last: its listener uses the members above
};

}  // namespace

std::unique_ptr<Pinger> MakeRawCyclonePinger(int domain, const std::string& config_file) {
  return std::make_unique<RawPinger>(domain, config_file);
}

void RunRawCycloneEcho(int domain, const std::string& config_file, const std::atomic<bool>& stop) {
  std::atomic<dds_entity_t> writer{0};
  Endpoints endpoints(domain, config_file, kPongTopic, kPingTopic, [&writer](dds_entity_t r) {
    TakeAll(r, [&](const Wire& sample) {
      if (const dds_entity_t w = writer.load(); w > 0) dds_write(w, &sample);
    });
  });
  writer = endpoints.writer();
  std::cout << "ready" << std::endl;
  while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // idle until told
}

}  // namespace overwatch::dds::bench
