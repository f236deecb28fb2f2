#pragma once
// Fast DDS writers and readers, for any vendor-neutral struct T with a Binding<T> (the generated
// glue): the templates behind CreateWriter<T>/CreateReader<T>. fastdds_entities.cpp
// instantiates them for the topic types of idl/; a test instantiates them for the types of its
// own IDL the same way (OVERWATCH_DDS_FASTDDS_INSTANTIATE), after including that IDL's glue.
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "fastdds_checked_type.hpp"
#include "fastdds_convert.hpp"
#include "fastdds_errors.hpp"
#include "fastdds_listeners.hpp"
#include "fastdds_participant.hpp"
#include "fastdds_qos.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::dds::fastdds {

namespace fdds = eprosima::fastdds::dds;
using detail::Operation;

inline std::shared_ptr<FastDdsParticipant> AsFastDds(const detail::ParticipantPtr& participant) {
  auto fast = std::dynamic_pointer_cast<FastDdsParticipant>(participant);
  if (!fast) {
    detail::ThrowVendorError(Operation::kCreate, "participant is not a Fast DDS participant");
  }
  return fast;
}

template <class T>
fdds::Topic* TopicFor(FastDdsParticipant& participant, const std::string& name) {
  const fdds::TypeSupport type(
      std::make_unique<CheckedPubSub<typename Binding<T>::PubSub>>().release());
  return participant.GetTopic(name, type);
}

// Whether T's wire type has a fixed maximum size (no unbounded string or sequence).
template <class T>
bool IsBounded() {
  return typename Binding<T>::PubSub().is_bounded();
}

template <class T>
class FastWriter : public detail::WriterImpl<T> {
 public:
  FastWriter(std::shared_ptr<FastDdsParticipant> participant, const detail::EndpointSpec& spec)
      : participant_(std::move(participant)), listener_(*spec.events) {
    fdds::Topic* topic = TopicFor<T>(*participant_, spec.topic);
    writer_ = CheckCreated(participant_->publisher()->create_datawriter(
                               topic, ToWriterQos(spec.qos, IsBounded<T>(), TypeHashUserData(Binding<T>::kRos2TypeHash)), &listener_,
                               fdds::StatusMask::all()),
                           "Fast DDS writer on " + spec.topic);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kWriter, spec.topic, ToGuid(writer_->guid())});
  }

  ~FastWriter() override {
    writer_->set_listener(nullptr);
    participant_->publisher()->delete_datawriter(writer_);
  }

  void Write(const T& sample) override {
    std::lock_guard<std::mutex> lock(mutex_);
    Binding<T>::ToWire(sample, wire_);
    if (!writer_->write(&wire_)) {
      detail::ThrowVendorError(Operation::kIo,
                               "Fast DDS write on " + writer_->get_topic()->get_name());
    }
  }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  WriterListener listener_;
  fdds::DataWriter* writer_ = nullptr;
  std::optional<detail::EntityRegistration> registration_;
  std::mutex mutex_;                // guards wire_
  typename Binding<T>::Wire wire_;  // reused: keeps sequence capacity between writes
};

template <class T>
class FastReader : public detail::ReaderImpl<T> {
 public:
  FastReader(std::shared_ptr<FastDdsParticipant> participant, const detail::EndpointSpec& spec)
      : participant_(std::move(participant)), listener_(*spec.events) {
    fdds::Topic* topic = TopicFor<T>(*participant_, spec.topic);
    reader_ = CheckCreated(participant_->subscriber()->create_datareader(
                               topic, ToReaderQos(spec.qos, IsBounded<T>(), TypeHashUserData(Binding<T>::kRos2TypeHash)), &listener_,
                               fdds::StatusMask::all()),
                           "Fast DDS reader on " + spec.topic);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kReader, spec.topic, ToGuid(reader_->guid())});
  }

  ~FastReader() override {
    reader_->set_listener(nullptr);
    participant_->subscriber()->delete_datareader(reader_);
  }

  std::size_t Take(std::vector<T>& out, std::size_t max_samples) override {
    std::size_t taken = 0;
    fdds::SampleInfo info;
    while (taken < max_samples) {
      typename Binding<T>::Wire wire;
      const ReturnCode rc = reader_->take_next_sample(&wire, &info);
      if (rc == ReturnCode::RETCODE_NO_DATA) break;
      Check(rc, Operation::kIo, "Fast DDS take on " + reader_->get_topicdescription()->get_name());
      if (!info.valid_data) continue;
      Binding<T>::FromWire(std::move(wire), out.emplace_back());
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

template <class T>
std::unique_ptr<detail::WriterImpl<T>> CreateWriter(const detail::ParticipantPtr& participant,
                                                    const detail::EndpointSpec& spec) {
  return std::make_unique<FastWriter<T>>(AsFastDds(participant), spec);
}

template <class T>
std::unique_ptr<detail::ReaderImpl<T>> CreateReader(const detail::ParticipantPtr& participant,
                                                    const detail::EndpointSpec& spec) {
  return std::make_unique<FastReader<T>>(AsFastDds(participant), spec);
}

// Explicit instantiations of CreateWriter<T>/CreateReader<T>, inside this namespace.
#define OVERWATCH_DDS_FASTDDS_INSTANTIATE(T)                                   \
  template std::unique_ptr<detail::WriterImpl<T>> CreateWriter<T>(             \
      const detail::ParticipantPtr&, const detail::EndpointSpec&);             \
  template std::unique_ptr<detail::ReaderImpl<T>> CreateReader<T>(             \
      const detail::ParticipantPtr&, const detail::EndpointSpec&);

}  // namespace overwatch::dds::fastdds
