#pragma once
// Vendor-neutral mirrors of idl/nav_msgs and idl/rosgraph_msgs (same fields, same order).
#include <cstdint>
#include <string>
#include <vector>

#include "overwatch/msgs/builtin_interfaces.hpp"
#include "overwatch/msgs/geometry_msgs.hpp"

namespace overwatch::msgs {

// nav_msgs/msg/Odometry: pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
};

// nav_msgs/msg/MapMetaData.
struct MapMetaData {
  Time map_load_time;
  float resolution = 0;  // metres per cell
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  Pose origin;  // corner of cell (0, 0) in the map frame
};

// nav_msgs/msg/OccupancyGrid: row-major from the origin; 0..100 percent, -1 unknown.
struct OccupancyGrid {
  Header header;
  MapMetaData info;
  std::vector<std::int8_t> data;
};

// rosgraph_msgs/msg/Clock.
struct Clock {
  Time clock;
};

inline bool operator==(const Odometry& a, const Odometry& b) {
  return a.header == b.header && a.child_frame_id == b.child_frame_id && a.pose == b.pose &&
         a.twist == b.twist;
}
inline bool operator==(const MapMetaData& a, const MapMetaData& b) {
  return a.map_load_time == b.map_load_time && a.resolution == b.resolution &&
         a.width == b.width && a.height == b.height && a.origin == b.origin;
}
inline bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
  return a.header == b.header && a.info == b.info && a.data == b.data;
}
inline bool operator==(const Clock& a, const Clock& b) { return a.clock == b.clock; }

}  // namespace overwatch::msgs
