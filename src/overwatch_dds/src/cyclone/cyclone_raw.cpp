// Cyclone DDS raw writers and readers: a topic of the pass-through sertype
// (cyclone_raw_sertype.hpp), dds_writecdr / dds_takecdr.
#include <algorithm>
#include <optional>
#include <array>
#include <memory>
#include <string>

#include "cyclone_errors.hpp"
#include "cyclone_listeners.hpp"
#include "cyclone_participant.hpp"
#include "cyclone_qos.hpp"
#include "cyclone_raw_sertype.hpp"
#include "overwatch/dds/detail/raw_backend.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::dds::cyclone {

namespace {

using detail::Operation;

std::shared_ptr<CycloneParticipant> AsCyclone(const detail::ParticipantPtr& participant) {
  auto cyclone = std::dynamic_pointer_cast<CycloneParticipant>(participant);
  if (!cyclone) detail::ThrowVendorError(Operation::kCreate, "participant is not a Cyclone DDS participant");
  return cyclone;
}

// A topic entity of its own (deleted with the endpoint), and the sertype Cyclone uses for it.
class RawTopic {
 public:
  RawTopic(const CycloneParticipant& participant, const detail::RawEndpointSpec& spec) {
    sertype_ = NewRawSertype(spec.type_name);
    const dds_entity_t topic = dds_create_topic_sertype(participant.handle(), spec.endpoint.topic.c_str(),
                                                        &sertype_, nullptr, nullptr, nullptr);
    if (topic < 0) FreeRawSertype(sertype_);  // not handed over
    topic_ = Check(topic, Operation::kCreate,
                   "Cyclone DDS raw topic " + spec.endpoint.topic + " (" + spec.type_name + ")");
  }
  ~RawTopic() { dds_delete(topic_); }
  RawTopic(const RawTopic&) = delete;
  RawTopic& operator=(const RawTopic&) = delete;

  dds_entity_t handle() const { return topic_; }
  const ddsi_sertype* sertype() const { return sertype_; }

 private:
  ddsi_sertype* sertype_ = nullptr;
  dds_entity_t topic_ = 0;
};

class CycloneRawWriter : public detail::RawWriterImpl {
 public:
  CycloneRawWriter(std::shared_ptr<CycloneParticipant> participant, const detail::RawEndpointSpec& spec)
      : participant_(std::move(participant)), topic_(*participant_, spec), name_(spec.endpoint.topic) {
    const QosPtr qos = ToQos(spec.endpoint.qos, TypeHashUserData(spec.type_hash));
    const ListenerPtr listener = MakeWriterListener(*spec.endpoint.events);
    writer_ = Check(dds_create_writer(participant_->handle(), topic_.handle(), qos.get(), listener.get()),
                    Operation::kCreate, "Cyclone DDS raw writer on " + name_);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kWriter, name_, GuidOf(writer_)});
  }

  ~CycloneRawWriter() override { dds_delete(writer_); }  // waits for running listeners

  // dds_writecdr consumes the serdata's reference.
  void Write(const std::uint8_t* data, std::size_t size) override {
    Check(dds_writecdr(writer_, RawSerdata(topic_.sertype(), data, size)), Operation::kIo,
          "Cyclone DDS raw write on " + name_);
  }

 private:
  std::shared_ptr<CycloneParticipant> participant_;
  RawTopic topic_;
  std::string name_;
  dds_entity_t writer_ = 0;
  std::optional<detail::EntityRegistration> registration_;
};

class CycloneRawReader : public detail::RawReaderImpl {
 public:
  CycloneRawReader(std::shared_ptr<CycloneParticipant> participant, const detail::RawEndpointSpec& spec)
      : participant_(std::move(participant)), topic_(*participant_, spec), name_(spec.endpoint.topic) {
    const QosPtr qos = ToQos(spec.endpoint.qos, TypeHashUserData(spec.type_hash));
    const ListenerPtr listener = MakeReaderListener(*spec.endpoint.events);
    reader_ = Check(dds_create_reader(participant_->handle(), topic_.handle(), qos.get(), listener.get()),
                    Operation::kCreate, "Cyclone DDS raw reader on " + name_);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kReader, name_, GuidOf(reader_)});
  }

  ~CycloneRawReader() override { dds_delete(reader_); }

  std::size_t Take(std::vector<RawSample>& out, std::size_t max_samples) override {
    constexpr std::uint32_t kBatch = 16;
    std::size_t taken = 0;
    while (taken < max_samples) {
      std::array<ddsi_serdata*, kBatch> data{};
      std::array<dds_sample_info_t, kBatch> infos{};
      const auto want = static_cast<std::uint32_t>(std::min<std::size_t>(kBatch, max_samples - taken));
      const dds_return_t n = dds_takecdr(reader_, data.data(), want, infos.data(), DDS_ANY_STATE);
      // Every returned serdata carries a reference: drop each, also when copying one fails.
      std::size_t released = 0;
      try {
        Check(n, Operation::kIo, "Cyclone DDS raw take on " + name_);
        for (; released < static_cast<std::size_t>(n); ++released) {
          if (infos[released].valid_data) {
            out.push_back(RawSample{SerializedBytes(data[released]), infos[released].source_timestamp});
            ++taken;
          }
          Unref(data[released]);
        }
      } catch (...) {
        for (; n > 0 && released < static_cast<std::size_t>(n); ++released) Unref(data[released]);
        throw;
      }
      if (static_cast<std::uint32_t>(n) < want) break;
    }
    return taken;
  }

 private:
  std::shared_ptr<CycloneParticipant> participant_;
  RawTopic topic_;
  std::string name_;
  dds_entity_t reader_ = 0;
  std::optional<detail::EntityRegistration> registration_;
};

}  // namespace

std::unique_ptr<detail::RawWriterImpl> CreateRawWriter(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec) {
  return std::make_unique<CycloneRawWriter>(AsCyclone(participant), spec);
}

std::unique_ptr<detail::RawReaderImpl> CreateRawReader(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec) {
  return std::make_unique<CycloneRawReader>(AsCyclone(participant), spec);
}

}  // namespace overwatch::dds::cyclone
