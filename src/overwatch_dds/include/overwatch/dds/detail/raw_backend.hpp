#pragma once
// The seam between RawWriter/RawReader and the vendor backends (src/fastdds/fastdds_raw.cpp,
// src/cyclone/cyclone_raw.cpp). No vendor type here.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/dds/detail/backend.hpp"

namespace overwatch::dds {

// One received sample as on the wire.
struct RawSample {
  std::vector<std::uint8_t> data;      // CDR with its 4-byte encapsulation header
  std::int64_t source_timestamp_ns = 0;  // the writer's timestamp (publish time), Unix epoch
};

}  // namespace overwatch::dds

namespace overwatch::dds::detail {

struct RawEndpointSpec {
  EndpointSpec endpoint;
  std::string type_name;
  std::string type_hash;  // "RIHS01_..." (type_hash.hpp) or empty: none announced
};

class RawWriterImpl {
 public:
  virtual ~RawWriterImpl() = default;
  virtual void Write(const std::uint8_t* data, std::size_t size) = 0;  // throws IoError
};

class RawReaderImpl {
 public:
  virtual ~RawReaderImpl() = default;
  // Appends up to max_samples taken samples (valid data only) to out; returns how many.
  virtual std::size_t Take(std::vector<RawSample>& out, std::size_t max_samples) = 0;
};

}  // namespace overwatch::dds::detail

namespace overwatch::dds::fastdds {
std::unique_ptr<detail::RawWriterImpl> CreateRawWriter(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec);
std::unique_ptr<detail::RawReaderImpl> CreateRawReader(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec);
}  // namespace overwatch::dds::fastdds

namespace overwatch::dds::cyclone {
std::unique_ptr<detail::RawWriterImpl> CreateRawWriter(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec);
std::unique_ptr<detail::RawReaderImpl> CreateRawReader(const detail::ParticipantPtr& participant,
                                                       const detail::RawEndpointSpec& spec);
}  // namespace overwatch::dds::cyclone
