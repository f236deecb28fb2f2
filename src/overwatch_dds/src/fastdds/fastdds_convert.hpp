#pragma once
// What the generated Fast DDS glue (fastdds_glue.hpp, written by overwatch_idlgen from the IDL)
// builds on: the Binding<T> it specializes and the helpers its conversions call.
//
// For every IDL struct the glue defines, in namespace overwatch::dds::fastdds,
//   void ToWire(const msgs::T& in, <fastddsgen class>& out);   copies into out; throws
//       InvalidSampleError for a string or sequence over its IDL bound (fixed_string would
//       truncate silently), leaving out partly written
//   void FromWire(<fastddsgen class>&& in, msgs::T& out);      moves strings and sequences out
// and Binding<msgs::T> { Wire; PubSub (@topic structs); static ToWire; static FromWire }.
#include <cstddef>
#include <string>

#include <fastrtps/utils/fixed_size_string.hpp>

#include "../wire_bounds.hpp"

namespace overwatch::dds::fastdds {

// Binding<T>: the fastddsgen class (Wire) and TopicDataType (PubSub) that carry the
// vendor-neutral struct T, and the conversions. Specialized by the generated glue only.
template <class T>
struct Binding;

namespace wire {

using dds::wire::CheckSize;

template <std::size_t N>
void CopyBounded(const std::string& in, eprosima::fastrtps::fixed_string<N>& out,
                 const char* field) {
  dds::wire::CheckLength(in.size(), N, field);
  out = in;
}

}  // namespace wire

}  // namespace overwatch::dds::fastdds
