#pragma once
// rosbag2's conventions for ROS 2 bags in MCAP, so that `ros2 bag info/play` and Foxglove
// read overwatch's bags: header profile "ros2"; one schema per type, named "pkg/msg/Type",
// encoding "ros2msg", holding the .msg text; one channel per topic, named as ROS 2 names it
// ("/r4/cmd_vel"), message encoding "cdr" (the sample as on the wire, with its 4-byte
// encapsulation header), metadata "offered_qos_profiles" (YAML, below) and "topic_type_hash";
// a Metadata record "rosbag2" with key "ROS_DISTRO". No DDS dependency: names are strings.
// Writers that join a topic after its channel was written: see Ros2BagWriter::AddOfferedQos.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/bag/mcap_writer.hpp"

namespace overwatch::bag {

inline constexpr const char* kRos2Profile = "ros2";
inline constexpr const char* kRos2SchemaEncoding = "ros2msg";
inline constexpr const char* kCdrEncoding = "cdr";
inline constexpr const char* kOfferedQosKey = "offered_qos_profiles";
inline constexpr const char* kTypeHashKey = "topic_type_hash";
inline constexpr const char* kRosbag2MetadataName = "rosbag2";
inline constexpr const char* kRosDistroKey = "ROS_DISTRO";
// The Metadata record of every writer's offer of the topics that writers joined late: key the
// ROS topic name, value the offered_qos_profiles YAML of all of them (AddOfferedQos).
inline constexpr const char* kOfferedQosMetadataName = "offered_qos_profiles";

// "rt/r4/cmd_vel" -> "/r4/cmd_vel"; a name without the "rt/" prefix is not a ROS topic and is
// returned unchanged. DdsTopicName is the inverse ("/r4/cmd_vel" -> "rt/r4/cmd_vel").
std::string RosTopicName(std::string_view dds_topic);
std::string DdsTopicName(std::string_view ros_topic);
// "geometry_msgs::msg::dds_::Twist_" -> "geometry_msgs/msg/Twist"; other names get "::"
// replaced by "/". DdsTypeName is the inverse for "pkg/msg/Type".
std::string RosTypeName(std::string_view dds_type);
std::string DdsTypeName(std::string_view ros_type);

// One offered QoS profile as rosbag2 records it (rmw_qos_profile_t). The enum values are
// rmw's, which is what the YAML holds.
struct RecordedQos {
  enum class History : int { kSystemDefault = 0, kKeepLast = 1, kKeepAll = 2, kUnknown = 3 };
  enum class Reliability : int { kSystemDefault = 0, kReliable = 1, kBestEffort = 2, kUnknown = 3 };
  enum class Durability : int { kSystemDefault = 0, kTransientLocal = 1, kVolatile = 2, kUnknown = 3 };
  enum class Liveliness : int { kSystemDefault = 0, kAutomatic = 1, kManualByTopic = 3, kUnknown = 4 };

  History history = History::kKeepLast;
  std::uint32_t depth = 10;
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  std::optional<std::uint64_t> deadline_ns;  // empty: infinite
  std::optional<std::uint64_t> lifespan_ns;  // empty: infinite
  Liveliness liveliness = Liveliness::kAutomatic;
  std::optional<std::uint64_t> liveliness_lease_ns;  // empty: infinite
};
bool operator==(const RecordedQos& a, const RecordedQos& b);

// The YAML list rosbag2 stores in offered_qos_profiles, in the integer form that every rosbag2
// reads for a bag without metadata.yaml (infinite = sec 9223372036, nsec 854775807).
std::string OfferedQosProfilesYaml(const std::vector<RecordedQos>& profiles);
// Reads that YAML back (integers, or the names newer rosbag2 writes). Throws
// std::invalid_argument naming the key and the value.
std::vector<RecordedQos> ParseOfferedQosProfiles(const std::string& yaml);

class McapReader;
struct Channel;
// The offered_qos_profiles YAML of every writer of channel's topic: the one of the
// "offered_qos_profiles" Metadata record when the topic is in it (writers that joined late),
// else the channel's; empty when neither has one. Throws BagIoError (reading the metadata).
std::string OfferedQosYamlOf(const McapReader& reader, const Channel& channel);

class Ros2BagWriter {
 public:
  // options.profile is set to "ros2"; the "rosbag2" metadata record is written at once (so a
  // file cut short has it too). Throws BagIoError, std::invalid_argument.
  Ros2BagWriter(const std::filesystem::path& file, McapWriterOptions options,
                std::string ros_distro = "humble");

  // A channel for ros_topic ("/r4/cmd_vel") of ros_type ("geometry_msgs/msg/Twist"), whose
  // schema is msg_definition (written once per type). One channel per topic: adding a topic
  // twice throws std::invalid_argument.
  ChannelId AddTopic(const std::string& ros_topic, const std::string& ros_type,
                     const std::string& msg_definition, const std::vector<RecordedQos>& offered,
                     const std::string& type_hash = "");
  // A writer of channel's topic discovered after AddTopic: its offer joins the topic's list. An
  // MCAP channel record cannot change once written (every copy must be identical), so the
  // channel keeps the offers known at AddTopic, and Close writes the complete lists of the
  // topics that grew into the "offered_qos_profiles" Metadata record (OfferedQosYamlOf reads
  // either). Throws std::invalid_argument for an unknown channel.
  void AddOfferedQos(ChannelId channel, const RecordedQos& offered);
  // cdr: the serialized sample with its encapsulation header. Sequence numbers are per channel.
  void Write(ChannelId channel, Timestamp log_time, Timestamp publish_time,
             const std::uint8_t* cdr, std::size_t size);
  // Closes the MCAP file (McapWriter::Close). Throws BagIoError.
  void Close();

  McapWriter& mcap() { return writer_; }

 private:
  McapWriter writer_;
  std::string ros_distro_;
  std::map<std::string, SchemaId> schemas_;   // by type
  std::map<std::string, ChannelId> topics_;
  std::map<ChannelId, std::uint32_t> sequence_;
  struct Offers {
    std::string topic;
    std::vector<RecordedQos> profiles;
    bool grew = false;  // a writer joined after AddTopic
  };
  std::map<ChannelId, Offers> offers_;
  bool closed_ = false;
};

}  // namespace overwatch::bag
