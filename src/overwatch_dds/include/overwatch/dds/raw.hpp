#pragma once
// Raw (serialized) writers and readers: a sample exactly as on the wire, CDR with its 4-byte
// encapsulation header, for any topic name and type name, with a QosProfile; no generated code.
// What `overwatch topic echo/pub` and `bag record/play` stand on. Either vendor, chosen by the
// Participant. Both sides interoperate with typed Writer<T>/Reader<T> and with other vendors:
// the bytes are the same.
//
// A raw entity registers its type name with a pass-through type. Do not create raw and typed
// (Writer<T>/Reader<T>) entities of the same type name on one Participant: Fast DDS keeps one
// type per name and participant. Raw entities refuse when the typed one came first (EntityError);
// use a separate Participant for raw entities (the CLI does).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/dds/detail/raw_backend.hpp"
#include "overwatch/dds/events.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

class RawWriter {
 public:
  // type_name as on the wire, e.g. "geometry_msgs::msg::dds_::Twist_". type_hash: the ROS 2
  // type hash to announce in USER_DATA ("RIHS01_...", type_hash.hpp), or empty for none.
  // Throws EntityError, std::invalid_argument for an invalid qos, an empty topic or type name
  // or a type_hash that is neither empty nor RIHS01.
  RawWriter(const Participant& participant, std::string topic, std::string type_name,
            const QosProfile& qos, EventCallbacks callbacks = {}, std::string type_hash = {});

  // data: CDR with its encapsulation header (at least 4 bytes; the header's first byte 0 and
  // second byte 0 or 1, i.e. CDR big or little endian: what XCDR1 @final types use). Throws
  // InvalidSampleError (nothing sent) or IoError.
  void Write(const std::uint8_t* data, std::size_t size);
  void Write(const std::vector<std::uint8_t>& data) { Write(data.data(), data.size()); }

  const std::string& topic() const { return events_->topic(); }
  const std::string& type_name() const { return type_name_; }
  const EntityEvents& events() const { return *events_; }
  bool WaitForReaders(int count, Duration timeout) const;

 private:
  std::unique_ptr<EntityEvents> events_;  // destroyed last: impl_'s listeners write to it
  std::string type_name_;
  std::unique_ptr<detail::RawWriterImpl> impl_;
};

class RawReader {
 public:
  static constexpr std::size_t kAll = std::numeric_limits<std::size_t>::max();

  // As RawWriter's. Throws EntityError, std::invalid_argument.
  RawReader(const Participant& participant, std::string topic, std::string type_name,
            const QosProfile& qos, EventCallbacks callbacks = {}, std::string type_hash = {});

  // Removes and returns up to max_samples received samples, oldest first. Throws IoError.
  std::vector<RawSample> Take(std::size_t max_samples = kAll);
  // As Reader<T>::WaitForData.
  bool WaitForData(Duration timeout) const;
  bool WaitForWriters(int count, Duration timeout) const;

  const std::string& topic() const { return events_->topic(); }
  const std::string& type_name() const { return type_name_; }
  const EntityEvents& events() const { return *events_; }

 private:
  std::unique_ptr<EntityEvents> events_;
  std::string type_name_;
  std::unique_ptr<detail::RawReaderImpl> impl_;
  std::uint64_t taken_notifications_ = 0;
};

}  // namespace overwatch::dds
