#pragma once
// Both vendors' receive and send paths for the topic types of idl/, without a participant, as
// the DDS targets see them (dds_wire_fuzz.cpp). Each vendor's half is its own translation unit
// (dds_fastdds_codec.cpp, dds_cyclone_codec.cpp: the two generated trees share header names),
// so this header names only the vendor-neutral structs.
//
// A payload is what a DATA submessage carries: a 4-byte encapsulation header (CDR_BE 00 00 or
// CDR_LE 00 01, then two option bytes) and the XCDR1 body.
//   Decode: the vendor's deserializer on the payload (Fast DDS: the fastddsgen TopicDataType's
//     deserialize, what a DataReader calls; Cyclone: dds_stream_normalize_data, the check a
//     received serdata gets, then dds_stream_read into the idlc C struct), then the generated
//     FromWire. false when the vendor refuses the payload.
//   Encode: the generated ToWire, then the vendor's serializer (little-endian). Throws
//     dds::InvalidSampleError for a string or sequence over its IDL bound.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "overwatch/msgs/topic_types.hpp"

namespace overwatch::fuzz {

using Payload = std::vector<std::uint8_t>;

namespace fastdds {
template <class T>
bool Decode(const std::uint8_t* data, std::size_t size, T& out);
template <class T>
Payload Encode(const T& sample);
}  // namespace fastdds

namespace cyclone {
template <class T>
bool Decode(const std::uint8_t* data, std::size_t size, T& out);
template <class T>
Payload Encode(const T& sample);
}  // namespace cyclone

}  // namespace overwatch::fuzz
