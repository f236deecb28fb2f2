// RawWriter / RawReader: validation and the one vendor switch for raw entities.
#include "overwatch/dds/raw.hpp"

#include <stdexcept>
#include <utility>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::dds {

namespace {

void CheckNames(const std::string& topic, const std::string& type_name,
                const std::string& type_hash) {
  if (topic.empty()) throw std::invalid_argument("raw entity: empty topic name");
  if (type_name.empty()) throw std::invalid_argument("raw entity on " + topic + ": empty type name");
  if (!type_hash.empty() && !IsRihs01(type_hash)) {
    throw std::invalid_argument("raw entity on " + topic + ": type hash \"" + type_hash +
                                "\" is not RIHS01_ and 64 lowercase hex digits");
  }
}

std::unique_ptr<detail::RawWriterImpl> CreateRawWriter(const detail::ParticipantPtr& p,
                                                       const detail::RawEndpointSpec& spec) {
  switch (p->vendor()) {
    case Vendor::kFastDds: return fastdds::CreateRawWriter(p, spec);
    case Vendor::kCycloneDds: return cyclone::CreateRawWriter(p, spec);
  }
  return nullptr;  // unreachable: the switch is exhaustive (-Wswitch)
}

std::unique_ptr<detail::RawReaderImpl> CreateRawReader(const detail::ParticipantPtr& p,
                                                       const detail::RawEndpointSpec& spec) {
  switch (p->vendor()) {
    case Vendor::kFastDds: return fastdds::CreateRawReader(p, spec);
    case Vendor::kCycloneDds: return cyclone::CreateRawReader(p, spec);
  }
  return nullptr;  // unreachable: the switch is exhaustive (-Wswitch)
}

}  // namespace

RawWriter::RawWriter(const Participant& participant, std::string topic, std::string type_name,
                     const QosProfile& qos, EventCallbacks callbacks, std::string type_hash)
    : events_(std::make_unique<EntityEvents>(std::move(topic), EntityKind::kWriter,
                                             std::move(callbacks))),
      type_name_(std::move(type_name)) {
  CheckNames(events_->topic(), type_name_, type_hash);
  qos.Validate();
  impl_ = CreateRawWriter(participant.impl(),
                          {detail::EndpointSpec{events_->topic(), qos, events_.get()}, type_name_,
                           std::move(type_hash)});
}

void RawWriter::Write(const std::uint8_t* data, std::size_t size) {
  if (size < 4) {
    throw InvalidSampleError(topic() + ": " + std::to_string(size) +
                             " bytes, less than a CDR encapsulation header");
  }
  if (data[0] != 0 || data[1] > 1) {
    throw InvalidSampleError(topic() + ": encapsulation " + std::to_string(data[0]) + "," +
                             std::to_string(data[1]) + " is not CDR (0,0 or 0,1)");
  }
  impl_->Write(data, size);
}

bool RawWriter::WaitForReaders(int count, Duration timeout) const {
  return events_->WaitFor([count](const EventCounts& c) { return c.matched >= count; }, timeout);
}

RawReader::RawReader(const Participant& participant, std::string topic, std::string type_name,
                     const QosProfile& qos, EventCallbacks callbacks, std::string type_hash)
    : events_(std::make_unique<EntityEvents>(std::move(topic), EntityKind::kReader,
                                             std::move(callbacks))),
      type_name_(std::move(type_name)) {
  CheckNames(events_->topic(), type_name_, type_hash);
  qos.Validate();
  impl_ = CreateRawReader(participant.impl(),
                          {detail::EndpointSpec{events_->topic(), qos, events_.get()}, type_name_,
                           std::move(type_hash)});
}

std::vector<RawSample> RawReader::Take(std::size_t max_samples) {
  taken_notifications_ = events_->counts().data_available;
  std::vector<RawSample> out;
  impl_->Take(out, max_samples);
  return out;
}

bool RawReader::WaitForData(Duration timeout) const {
  const auto seen = taken_notifications_;
  return events_->WaitFor([seen](const EventCounts& c) { return c.data_available > seen; },
                          timeout);
}

bool RawReader::WaitForWriters(int count, Duration timeout) const {
  return events_->WaitFor([count](const EventCounts& c) { return c.matched >= count; }, timeout);
}

}  // namespace overwatch::dds
