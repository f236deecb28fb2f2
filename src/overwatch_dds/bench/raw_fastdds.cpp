// The raw Fast DDS baseline for the round-trip bench: the same exchange as overwatch_dds's,
// written directly against the Fast DDS API and the fastddsgen class.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "bench_roles.hpp"
#include "overwatch_msgs/msg/RobotMessagePubSubTypes.h"

namespace overwatch::dds::bench {

namespace {

namespace fdds = eprosima::fastdds::dds;
using Wire = overwatch_msgs::msg::RobotMessage;

template <class Qos>
void Configure(Qos& qos) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  qos.data_sharing().off();
}

// One participant with a writer on `out` and a reader on `in`; on_data runs in the reader's
// listener.
class Endpoints : public fdds::DataReaderListener {
 public:
  Endpoints(int domain, const std::string& config, const char* out, const char* in,
            std::function<void(fdds::DataReader*)> on_data)
      : on_data_(std::move(on_data)) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos pqos;
    if (factory->load_XML_profiles_file(config) != ReturnCode::RETCODE_OK ||
        factory->get_participant_qos_from_profile("overwatch_participant", pqos) !=
            ReturnCode::RETCODE_OK) {
      throw std::runtime_error(config + ": cannot load the Fast DDS profile");
    }
    participant_ = factory->create_participant(domain, pqos);
    fdds::TypeSupport type(std::make_unique<overwatch_msgs::msg::RobotMessagePubSubType>().release());
    type.register_type(participant_);
    auto* out_topic = participant_->create_topic(out, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* in_topic = participant_->create_topic(in, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
    Configure(wqos);
    wqos.representation().m_value = {fdds::XCDR_DATA_REPRESENTATION};
    fdds::DataReaderQos rqos = fdds::DATAREADER_QOS_DEFAULT;
    Configure(rqos);
    writer_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)
                  ->create_datawriter(out_topic, wqos, &writer_listener_);
    reader_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)
                  ->create_datareader(in_topic, rqos, this);
  }

  ~Endpoints() override {
    reader_->set_listener(nullptr);
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  void on_data_available(fdds::DataReader* reader) override { on_data_(reader); }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    reader_matched_ = s.current_count;
  }

  bool Matched() const { return reader_matched_ > 0 && writer_listener_.matched > 0; }
  fdds::DataWriter* writer() const { return writer_; }
  fdds::DataReader* reader() const { return reader_; }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  struct WriterListener : fdds::DataWriterListener {
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
      matched = s.current_count;
    }
    std::atomic<int> matched{0};
  };

  std::function<void(fdds::DataReader*)> on_data_;
  WriterListener writer_listener_;
  std::atomic<int> reader_matched_{0};
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

class RawPinger : public Pinger {
 public:
  RawPinger(int domain, const std::string& config)
      : endpoints_(domain, config, kPingTopic, kPongTopic, [this](fdds::DataReader*) {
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
    Wire ping;
    ping.sender("bench");
    ping.text("PING");
    ping.number(number);
    endpoints_.writer()->write(&ping);
    while (std::chrono::steady_clock::now() - start < timeout) {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::milliseconds(10), [&] { return notifications_ > seen_; });
      seen_ = notifications_;
      lock.unlock();
      Wire pong;
      fdds::SampleInfo info;
      while (endpoints_.reader()->take_next_sample(&pong, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && pong.number() == number) return std::chrono::steady_clock::now() - start;
      }
    }
    return std::nullopt;
  }

 private:
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t notifications_ = 0;
  std::uint64_t seen_ = 0;
  Endpoints endpoints_;  // last: its listener uses the members above
};

}  // namespace

std::unique_ptr<Pinger> MakeRawFastDdsPinger(int domain, const std::string& config_file) {
  return std::make_unique<RawPinger>(domain, config_file);
}

void RunRawFastDdsEcho(int domain, const std::string& config_file, const std::atomic<bool>& stop) {
  std::atomic<fdds::DataWriter*> writer{nullptr};
  Endpoints endpoints(domain, config_file, kPongTopic, kPingTopic, [&writer](fdds::DataReader* r) {
    Wire sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (fdds::DataWriter* w = writer.load(); info.valid_data && w != nullptr) w->write(&sample);
    }
  });
  writer = endpoints.writer();
  std::cout << "ready" << std::endl;
  while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // idle until told
}

}  // namespace overwatch::dds::bench
