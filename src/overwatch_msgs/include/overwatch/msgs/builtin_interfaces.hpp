#pragma once
// Vendor-neutral mirrors of idl/builtin_interfaces and idl/std_msgs (same fields, same order).
// These plain structs are what overwatch_dds's Writer<T>/Reader<T> carry; the vendor types
// generated from the IDL never leave overwatch_dds.
#include <cstdint>
#include <string>

namespace overwatch::msgs {

// builtin_interfaces/msg/Time.
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;  // [0, 1e9)
};

// std_msgs/msg/Header.
struct Header {
  Time stamp;
  std::string frame_id;  // e.g. "r4/base_link", "map"; empty = not spatial
};

inline bool operator==(const Time& a, const Time& b) {
  return a.sec == b.sec && a.nanosec == b.nanosec;
}
inline bool operator==(const Header& a, const Header& b) {
  return a.stamp == b.stamp && a.frame_id == b.frame_id;
}

}  // namespace overwatch::msgs
