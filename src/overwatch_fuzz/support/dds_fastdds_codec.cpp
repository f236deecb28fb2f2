// Fast DDS half of dds_codec.hpp: the TopicDataType the readers register (CheckedPubSub over
// fastddsgen's Binding<T>::PubSub) and the generated conversions (fastdds_glue.hpp), explicitly
// instantiated for every topic type.
#include <cstring>
#include <utility>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds_codec.hpp"
#include "fastdds_checked_type.hpp"
#include "overwatch/msgs/fastdds_glue.hpp"

namespace overwatch::fuzz::fastdds {

template <class T>
bool Decode(const std::uint8_t* data, std::size_t size, T& out) {
  using B = dds::fastdds::Binding<T>;
  dds::fastdds::CheckedPubSub<typename B::PubSub> type;  // what the readers register
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  typename B::Wire wire;
  if (!type.deserialize(&payload, &wire)) return false;
  B::FromWire(std::move(wire), out);
  return true;
}

template <class T>
Payload Encode(const T& sample) {
  using B = dds::fastdds::Binding<T>;
  typename B::Wire wire;
  B::ToWire(sample, wire);
  typename B::PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&wire)());
  if (!type.serialize(&wire, &payload)) return {};
  return Payload(payload.data, payload.data + payload.length);
}

#define OVERWATCH_FUZZ_INSTANTIATE(T)                             \
  template bool Decode<T>(const std::uint8_t*, std::size_t, T&); \
  template Payload Encode<T>(const T&);
OVERWATCH_MSGS_FOR_EACH_TOPIC_TYPE(OVERWATCH_FUZZ_INSTANTIATE)
#undef OVERWATCH_FUZZ_INSTANTIATE

}  // namespace overwatch::fuzz::fastdds
