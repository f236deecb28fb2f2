// Fast DDS raw writers and readers: a TopicDataType whose sample is the serialized payload
// itself (std::vector<uint8_t>, encapsulation header included), copied in and out as is.
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "fastdds_errors.hpp"
#include "fastdds_listeners.hpp"
#include "fastdds_participant.hpp"
#include "fastdds_qos.hpp"
#include "overwatch/dds/detail/raw_backend.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::dds::fastdds {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using detail::Operation;
using Buffer = std::vector<std::uint8_t>;

// Initial payload size of the (growing) histories; samples may be any size.
constexpr std::uint32_t kInitialPayload = 512;

class SerializedType : public fdds::TopicDataType {
 public:
  explicit SerializedType(const std::string& type_name) {
    setName(type_name.c_str());
    m_typeSize = kInitialPayload;
    m_isGetKeyDefined = false;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const Buffer*>(data);
    if (payload->max_size < bytes.size()) payload->reserve(static_cast<std::uint32_t>(bytes.size()));
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = bytes[1] == 0 ? CDR_BE : CDR_LE;
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto& bytes = *static_cast<Buffer*>(data);
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<std::uint32_t>(static_cast<const Buffer*>(data)->size());
    return [size] { return size; };
  }

  void* createData() override { return new Buffer(); }
  void deleteData(void* data) override { delete static_cast<Buffer*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

std::shared_ptr<FastDdsParticipant> AsFastDds(const detail::ParticipantPtr& participant) {
  auto fast = std::dynamic_pointer_cast<FastDdsParticipant>(participant);
  if (!fast) detail::ThrowVendorError(Operation::kCreate, "participant is not a Fast DDS participant");
  return fast;
}

// The topic, with the pass-through type registered under type_name. Refuses a type name that
// generated code registered in this participant (one type per name: the bytes would be cast).
fdds::Topic* RawTopic(FastDdsParticipant& participant, const detail::RawEndpointSpec& spec) {
  const fdds::TypeSupport existing = participant.publisher()->get_participant()->find_type(spec.type_name);
  if (!existing.empty() && dynamic_cast<const SerializedType*>(existing.get()) == nullptr) {
    detail::ThrowVendorError(Operation::kCreate,
                             "raw entity on " + spec.endpoint.topic + ": type " + spec.type_name +
                                 " is registered by generated code in this participant; use "
                                 "another participant for raw entities");
  }
  const fdds::TypeSupport type(new SerializedType(spec.type_name));
  return participant.GetTopic(spec.endpoint.topic, type);
}

class FastRawWriter : public detail::RawWriterImpl {
 public:
  FastRawWriter(std::shared_ptr<FastDdsParticipant> participant, const detail::RawEndpointSpec& spec)
      : participant_(std::move(participant)), listener_(*spec.endpoint.events) {
    fdds::Topic* topic = RawTopic(*participant_, spec);
    writer_ = CheckCreated(participant_->publisher()->create_datawriter(
                               topic, ToWriterQos(spec.endpoint.qos, false, TypeHashUserData(spec.type_hash)), &listener_,
                               fdds::StatusMask::all()),
                           "Fast DDS raw writer on " + spec.endpoint.topic);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kWriter, spec.endpoint.topic, ToGuid(writer_->guid())});
  }

  ~FastRawWriter() override {
    writer_->set_listener(nullptr);
    participant_->publisher()->delete_datawriter(writer_);
  }

  void Write(const std::uint8_t* data, std::size_t size) override {
    std::lock_guard<std::mutex> lock(mutex_);
    buffer_.assign(data, data + size);
    if (!writer_->write(&buffer_)) {
      detail::ThrowVendorError(Operation::kIo, "Fast DDS raw write on " + writer_->get_topic()->get_name());
    }
  }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  WriterListener listener_;
  fdds::DataWriter* writer_ = nullptr;
  std::optional<detail::EntityRegistration> registration_;
  std::mutex mutex_;  // guards buffer_
  Buffer buffer_;
};

class FastRawReader : public detail::RawReaderImpl {
 public:
  FastRawReader(std::shared_ptr<FastDdsParticipant> participant, const detail::RawEndpointSpec& spec)
      : participant_(std::move(participant)), listener_(*spec.endpoint.events) {
    fdds::Topic* topic = RawTopic(*participant_, spec);
    reader_ = CheckCreated(participant_->subscriber()->create_datareader(
                               topic, ToReaderQos(spec.endpoint.qos, false, TypeHashUserData(spec.type_hash)), &listener_,
                               fdds::StatusMask::all()),
                           "Fast DDS raw reader on " + spec.endpoint.topic);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kReader, spec.endpoint.topic, ToGuid(reader_->guid())});
  }

  ~FastRawReader() override {
    reader_->set_listener(nullptr);
    participant_->subscriber()->delete_datareader(reader_);
  }

  std::size_t Take(std::vector<RawSample>& out, std::size_t max_samples) override {
    std::size_t taken = 0;
    fdds::SampleInfo info;
    while (taken < max_samples) {
      Buffer bytes;
      const ReturnCode rc = reader_->take_next_sample(&bytes, &info);
      if (rc == ReturnCode::RETCODE_NO_DATA) break;
      Check(rc, Operation::kIo, "Fast DDS raw take on " + reader_->get_topicdescription()->get_name());
      if (!info.valid_data) continue;
      out.push_back(RawSample{std::move(bytes), info.source_timestamp.to_ns()});
      ++taken;
    }
    return taken;
  }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  ReaderListener listener_;
  fdds::DataReader* reader_ = nullptr;
  std::optional<detail::EntityRegistration> registration_;
};

}  // namespace

std::unique_ptr<detail::RawWriterImpl> CreateRawWriter(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec) {
  return std::make_unique<FastRawWriter>(AsFastDds(participant), spec);
}

std::unique_ptr<detail::RawReaderImpl> CreateRawReader(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec) {
  return std::make_unique<FastRawReader>(AsFastDds(participant), spec);
}

}  // namespace overwatch::dds::fastdds
