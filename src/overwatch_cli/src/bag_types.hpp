#pragma once
// What `bag record` and `bag play` share: the ros2msg schema of every type we know (generated:
// overwatch/msgs/ros2msg.hpp), the offered QoS of discovered writers as rosbag2 records it, the
// QoS a player offers from what was recorded, and the publish time of a sample (header stamp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/bag/ros2_bag.hpp"
#include "overwatch/dds/endpoint_qos.hpp"
#include "overwatch/dds/qos.hpp"

namespace overwatch::cli {

// The .msg definition (dependencies included) of a ROS 2 type ("geometry_msgs/msg/Twist") of
// the IDL; nullopt for a type the IDL does not have.
std::optional<std::string_view> Ros2Definition(std::string_view ros_type);
// Its REP-2011 type hash ("RIHS01_..."), as ROS 2 Jazzy computes it; nullopt likewise.
std::optional<std::string_view> Ros2TypeHash(std::string_view ros_type);

// A discovered writer's offer, in rmw's terms. History and depth are kUnknown / 0 when the
// vendor does not announce them; lifespan is not in discovery (infinite).
bag::RecordedQos ToRecordedQos(const dds::EndpointQos& offered);

// What a recorder's reader requests so that it matches every writer in `offered`
// (rosbag2's rule: reliable only if all offer reliable, transient local only if all do), with a
// deep history (samples are taken on arrival).
dds::QosProfile RecorderQos(const std::vector<dds::EndpointQos>& offered);

// What a player offers for a channel recorded with `recorded`: reliability and durability as
// rosbag2 plays them (reliable / transient local only if every recorded writer was), depth the
// largest recorded (10 if none known), the shortest recorded deadline and lease (infinite if
// any writer had none), manual-by-topic liveliness only if every writer had it; `large`:
// samples over one datagram. Empty `recorded`: ROS 2's default profile.
dds::QosProfile PlaybackQos(const std::vector<bag::RecordedQos>& recorded, bool large);

// True when the type's first field is std_msgs/Header (constants aside): its stamp is then at
// bytes 4..12 of the sample.
bool StartsWithHeader(std::string_view definition);
// The header stamp of a CDR sample (encapsulation header included) in ns since the epoch;
// nullopt if the sample is too short or not CDR.
std::optional<std::int64_t> HeaderStampNs(const std::uint8_t* data, std::size_t size);

}  // namespace overwatch::cli
