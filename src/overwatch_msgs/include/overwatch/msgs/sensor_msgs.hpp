#pragma once
// Vendor-neutral mirrors of idl/sensor_msgs (same fields, same order).
#include <cstdint>
#include <string>
#include <vector>

#include "overwatch/msgs/builtin_interfaces.hpp"

namespace overwatch::msgs {

// sensor_msgs/msg/Image. overwatch cameras send encoding "rgb8", step = 3 * width.
struct Image {
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  // bytes per row
  std::vector<std::uint8_t> data;
};

// sensor_msgs/msg/LaserScan. Radians CCW, metres, seconds.
struct LaserScan {
  Header header;
  float angle_min = 0;
  float angle_max = 0;
  float angle_increment = 0;
  float time_increment = 0;
  float scan_time = 0;
  float range_min = 0;
  float range_max = 0;
  std::vector<float> ranges;
  std::vector<float> intensities;
};

inline bool operator==(const Image& a, const Image& b) {
  return a.header == b.header && a.height == b.height && a.width == b.width &&
         a.encoding == b.encoding && a.is_bigendian == b.is_bigendian && a.step == b.step &&
         a.data == b.data;
}
inline bool operator==(const LaserScan& a, const LaserScan& b) {
  return a.header == b.header && a.angle_min == b.angle_min && a.angle_max == b.angle_max &&
         a.angle_increment == b.angle_increment && a.time_increment == b.time_increment &&
         a.scan_time == b.scan_time && a.range_min == b.range_min &&
         a.range_max == b.range_max && a.ranges == b.ranges && a.intensities == b.intensities;
}

}  // namespace overwatch::msgs
