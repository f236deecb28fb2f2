#pragma once
// Cyclone DDS writers and readers, for any vendor-neutral struct T with a Binding<T> (the
// generated glue): the templates behind CreateWriter<T>/CreateReader<T>. cyclone_entities.cpp
// instantiates them for the topic types of idl/; a test instantiates them for the types of its
// own IDL the same way (OVERWATCH_DDS_CYCLONE_INSTANTIATE), after including that IDL's glue.
#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "cyclone_convert.hpp"
#include "cyclone_errors.hpp"
#include "cyclone_listeners.hpp"
#include "cyclone_participant.hpp"
#include "cyclone_qos.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::dds::cyclone {

using detail::Operation;

inline std::shared_ptr<CycloneParticipant> AsCyclone(const detail::ParticipantPtr& participant) {
  auto cyclone = std::dynamic_pointer_cast<CycloneParticipant>(participant);
  if (!cyclone) {
    detail::ThrowVendorError(Operation::kCreate, "participant is not a Cyclone DDS participant");
  }
  return cyclone;
}

template <class T>
class CycloneWriter : public detail::WriterImpl<T> {
 public:
  CycloneWriter(std::shared_ptr<CycloneParticipant> participant, const detail::EndpointSpec& spec)
      : participant_(std::move(participant)), topic_(spec.topic) {
    const dds_entity_t topic = participant_->GetTopic(spec.topic, Binding<T>::Descriptor());
    const QosPtr qos = ToQos(spec.qos, TypeHashUserData(Binding<T>::kRos2TypeHash));
    const ListenerPtr listener = MakeWriterListener(*spec.events);
    writer_ = Check(dds_create_writer(participant_->handle(), topic, qos.get(), listener.get()),
                    Operation::kCreate, "Cyclone DDS writer on " + spec.topic);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kWriter, spec.topic, GuidOf(writer_)});
  }

  // dds_delete waits for running listener callbacks.
  ~CycloneWriter() override { dds_delete(writer_); }

  void Write(const T& sample) override {
    typename Binding<T>::Wire wire{};
    wire::Scratch scratch;  // what wire borrows besides sample: lives until dds_write returns
    Binding<T>::ToWire(sample, wire, scratch);
    Check(dds_write(writer_, &wire), Operation::kIo, "Cyclone DDS write on " + topic_);
  }

 private:
  std::shared_ptr<CycloneParticipant> participant_;
  std::string topic_;
  dds_entity_t writer_ = 0;
  std::optional<detail::EntityRegistration> registration_;
};

// Returns a batch of loaned samples to the reader, also when converting one throws.
class Loan {
 public:
  static constexpr int kBatch = 16;
  explicit Loan(dds_entity_t reader) : reader_(reader) {}
  ~Loan() {
    if (count_ > 0) dds_return_loan(reader_, samples_.data(), count_);
  }
  Loan(const Loan&) = delete;
  Loan& operator=(const Loan&) = delete;

  int Take(int max, const std::string& topic) {
    count_ = Check(dds_take(reader_, samples_.data(), infos_.data(), static_cast<size_t>(max),
                            static_cast<uint32_t>(max)),
                   Operation::kIo, "Cyclone DDS take on " + topic);
    return count_;
  }
  bool Valid(int i) const { return infos_[i].valid_data; }
  const void* Sample(int i) const { return samples_[i]; }

 private:
  dds_entity_t reader_;
  std::array<void*, kBatch> samples_{};
  std::array<dds_sample_info_t, kBatch> infos_{};
  int count_ = 0;
};

template <class T>
class CycloneReader : public detail::ReaderImpl<T> {
 public:
  CycloneReader(std::shared_ptr<CycloneParticipant> participant, const detail::EndpointSpec& spec)
      : participant_(std::move(participant)), topic_(spec.topic) {
    const dds_entity_t topic = participant_->GetTopic(spec.topic, Binding<T>::Descriptor());
    const QosPtr qos = ToQos(spec.qos, TypeHashUserData(Binding<T>::kRos2TypeHash));
    const ListenerPtr listener = MakeReaderListener(*spec.events);
    reader_ = Check(dds_create_reader(participant_->handle(), topic, qos.get(), listener.get()),
                    Operation::kCreate, "Cyclone DDS reader on " + spec.topic);
    registration_.emplace(participant_->entities(),
                          detail::RegisteredEntity{EntityKind::kReader, spec.topic, GuidOf(reader_)});
  }

  ~CycloneReader() override { dds_delete(reader_); }

  std::size_t Take(std::vector<T>& out, std::size_t max_samples) override {
    std::size_t taken = 0;
    while (taken < max_samples) {
      Loan loan(reader_);
      const int n = loan.Take(static_cast<int>(std::min<std::size_t>(Loan::kBatch,
                                                                     max_samples - taken)),
                              topic_);
      for (int i = 0; i < n; ++i) {
        if (!loan.Valid(i)) continue;
        Binding<T>::FromWire(*static_cast<const typename Binding<T>::Wire*>(loan.Sample(i)),
                             out.emplace_back());
        ++taken;
      }
      if (n < Loan::kBatch) break;
    }
    return taken;
  }

 private:
  std::shared_ptr<CycloneParticipant> participant_;
  std::string topic_;
  dds_entity_t reader_ = 0;
  std::optional<detail::EntityRegistration> registration_;
};

template <class T>
std::unique_ptr<detail::WriterImpl<T>> CreateWriter(const detail::ParticipantPtr& participant,
                                                    const detail::EndpointSpec& spec) {
  return std::make_unique<CycloneWriter<T>>(AsCyclone(participant), spec);
}

template <class T>
std::unique_ptr<detail::ReaderImpl<T>> CreateReader(const detail::ParticipantPtr& participant,
                                                    const detail::EndpointSpec& spec) {
  return std::make_unique<CycloneReader<T>>(AsCyclone(participant), spec);
}

// Explicit instantiations of CreateWriter<T>/CreateReader<T>, inside this namespace.
#define OVERWATCH_DDS_CYCLONE_INSTANTIATE(T)                                   \
  template std::unique_ptr<detail::WriterImpl<T>> CreateWriter<T>(             \
      const detail::ParticipantPtr&, const detail::EndpointSpec&);             \
  template std::unique_ptr<detail::ReaderImpl<T>> CreateReader<T>(             \
      const detail::ParticipantPtr&, const detail::EndpointSpec&);

}  // namespace overwatch::dds::cyclone
