// Cyclone half of dds_codec.hpp: libddsc's CDR stream functions on the idlc topic descriptors
// (Binding<T>::Descriptor()) and the generated conversions (cyclone_glue.hpp), explicitly
// instantiated for every topic type. Decode follows what Cyclone does with a received sample:
// the payload is checked and byte-swapped in place by dds_stream_normalize_data (a refusal
// drops the sample), then read into a zeroed C struct (dds_stream_read), which FromWire copies.
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include "dds_codec.hpp"
#include "overwatch/msgs/cyclone_glue.hpp"

namespace overwatch::fuzz::cyclone {

namespace {

constexpr std::size_t kEncapsulationBytes = 4;
constexpr unsigned char kCdrLe[2] = {0x00, 0x01};  // CDR_LE as it is on the wire
constexpr unsigned char kCdrBe[2] = {0x00, 0x00};

struct FreeSample {
  const std::uint32_t* ops;
  void operator()(void* sample) const {
    dds_stream_free_sample(sample, ops);
    std::free(sample);
  }
};

}  // namespace

template <class T>
bool Decode(const std::uint8_t* data, std::size_t size, T& out) {
  using B = dds::cyclone::Binding<T>;
  const dds_topic_descriptor_t& desc = B::Descriptor();
  if (size < kEncapsulationBytes || data[0] != 0) return false;
  bool bswap = false;
  if (data[1] == kCdrLe[1]) {
    bswap = DDSRT_ENDIAN != DDSRT_LITTLE_ENDIAN;
  } else if (data[1] == kCdrBe[1]) {
    bswap = DDSRT_ENDIAN != DDSRT_BIG_ENDIAN;
  } else {
    return false;  // not plain XCDR1: Cyclone refuses other representations for these types
  }
  // An 8-byte aligned copy of the body (normalize swaps in place; Cyclone's receive buffers
  // are aligned).
  const std::size_t body = size - kEncapsulationBytes;
  if (body > UINT32_MAX) return false;
  std::vector<std::uint64_t> aligned((body + 7) / 8 + 1);
  char* bytes = reinterpret_cast<char*>(aligned.data());
  std::memcpy(bytes, data + kEncapsulationBytes, body);
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(bytes, &offset, static_cast<std::uint32_t>(body), bswap,
                                CDR_ENC_VERSION_1, desc.m_ops) == nullptr) {
    return false;
  }
  std::unique_ptr<void, FreeSample> sample(std::calloc(1, desc.m_size), FreeSample{desc.m_ops});
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(body), bytes, CDR_ENC_VERSION_1);
  dds_stream_read(&is, static_cast<char*>(sample.get()), desc.m_ops);
  dds_istream_fini(&is);
  B::FromWire(*static_cast<const typename B::Wire*>(sample.get()), out);
  return true;
}

template <class T>
Payload Encode(const T& sample) {
  using B = dds::cyclone::Binding<T>;
  typename B::Wire wire{};
  dds::cyclone::wire::Scratch scratch;
  B::ToWire(sample, wire, scratch);
  dds_ostreamLE_t os;
  dds_ostreamLE_init(&os, 0, CDR_ENC_VERSION_1);
  dds_stream_writeLE(&os, reinterpret_cast<const char*>(&wire), B::Descriptor().m_ops);
  Payload out = {kCdrLe[0], kCdrLe[1], 0, 0};
  out.insert(out.end(), os.x.m_buffer, os.x.m_buffer + os.x.m_index);
  dds_ostreamLE_fini(&os);
  return out;
}

#define OVERWATCH_FUZZ_INSTANTIATE(T)                             \
  template bool Decode<T>(const std::uint8_t*, std::size_t, T&); \
  template Payload Encode<T>(const T&);
OVERWATCH_MSGS_FOR_EACH_TOPIC_TYPE(OVERWATCH_FUZZ_INSTANTIATE)
#undef OVERWATCH_FUZZ_INSTANTIATE

}  // namespace overwatch::fuzz::cyclone
