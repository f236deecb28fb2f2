// rosbag2's conventions: names, offered_qos_profiles YAML, the records Ros2BagWriter writes.
#include <gtest/gtest.h>

#include "bag_test_support.hpp"

namespace overwatch::bag::test {
namespace {

TEST(Ros2Names, DdsAndRosNamesMapBothWays) {
  EXPECT_EQ(RosTopicName("rt/r4/cmd_vel"), "/r4/cmd_vel");
  EXPECT_EQ(RosTopicName("ros_discovery_info"), "ros_discovery_info");
  EXPECT_EQ(DdsTopicName("/r4/cmd_vel"), "rt/r4/cmd_vel");
  EXPECT_EQ(RosTypeName("geometry_msgs::msg::dds_::Twist_"), "geometry_msgs/msg/Twist");
  EXPECT_EQ(RosTypeName("overwatch_msgs::msg::dds_::RobotMessage_"), "overwatch_msgs/msg/RobotMessage");
  EXPECT_EQ(RosTypeName("plain::Type"), "plain/Type");
  EXPECT_EQ(DdsTypeName("geometry_msgs/msg/Twist"), "geometry_msgs::msg::dds_::Twist_");
  for (const char* t : {"nav_msgs/msg/OccupancyGrid", "rosgraph_msgs/msg/Clock"}) {
    EXPECT_EQ(RosTypeName(DdsTypeName(t)), t);
  }
}

TEST(Ros2Qos, YamlIsRosbag2sIntegerFormAndReadsBack) {
  RecordedQos commands;
  commands.depth = 1;
  commands.deadline_ns = 500'000'000;
  commands.liveliness_lease_ns = 1'500'000'000;
  RecordedQos map;
  map.depth = 1;
  map.durability = RecordedQos::Durability::kTransientLocal;
  map.reliability = RecordedQos::Reliability::kBestEffort;
  const std::string yaml = OfferedQosProfilesYaml({commands, map});
  EXPECT_EQ(yaml.rfind("- history: 1\n  depth: 1\n  reliability: 1\n  durability: 2\n  deadline:\n"
                       "    sec: 0\n    nsec: 500000000\n  lifespan:\n    sec: 9223372036\n"
                       "    nsec: 854775807\n  liveliness: 1\n  liveliness_lease_duration:\n"
                       "    sec: 1\n    nsec: 500000000\n  avoid_ros_namespace_conventions: false\n",
                       0),
            0u)
      << yaml;
  const auto back = ParseOfferedQosProfiles(yaml);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0] == commands);
  EXPECT_TRUE(back[1] == map);
}

TEST(Ros2Qos, ReadsTheNamedFormAndRefusesNonsense) {
  const auto q = ParseOfferedQosProfiles(
      "- history: keep_last\n  depth: 5\n  reliability: best_effort\n  durability: volatile\n"
      "  deadline: {sec: 2147483647, nsec: 4294967295}\n  lifespan: {sec: 0, nsec: 0}\n"
      "  liveliness: automatic\n  liveliness_lease_duration: {sec: 9223372036, nsec: 854775807}\n"
      "  avoid_ros_namespace_conventions: false\n");
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].reliability, RecordedQos::Reliability::kBestEffort);
  EXPECT_EQ(q[0].depth, 5u);
  EXPECT_FALSE(q[0].deadline_ns);  // Fast DDS's old infinity
  EXPECT_EQ(q[0].lifespan_ns, 0u);
  try {
    ParseOfferedQosProfiles("- history: 1\n  depth: 1\n  reliability: sometimes\n");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reliability: bad value \"sometimes\""), std::string::npos);
  }
  EXPECT_THROW(ParseOfferedQosProfiles("{not: a list}"), std::invalid_argument);
}

// Found by the qos_yaml fuzz target: an entry that is not a map threw YAML::BadSubscript.
TEST(Ros2Qos, AnEntryThatIsNotAMapIsAnInvalidArgument) {
  for (const char* yaml : {"[!tag v271.806]", "- 3", "- [history, depth]", "- ~"}) {
    try {
      ParseOfferedQosProfiles(yaml);
      ADD_FAILURE() << yaml << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("offered_qos_profiles: entry 1: not a map"),
                std::string::npos) << e.what();
    }
  }
}

// Found by the qos_yaml fuzz target: a value with carriage returns made a multi-line error.
TEST(Ros2Qos, ABadValueIsQuotedOnOneLine) {
  try {
    ParseOfferedQosProfiles("- history: 1\n  depth: 1\n  reliability: 1\n"
                            "  durability: \"transient_local\\r\\r\\n\"\n");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("durability: bad value \"transient_local\\x0d\\x0d\\x0a\""),
              std::string::npos) << what;
    EXPECT_EQ(what.find_first_of("\r\n"), std::string::npos) << what;
  }
}

TEST(Ros2BagWriter, WritesRosbag2sRecords) {
  TempDir dir;
  McapWriterOptions options;
  options.profile = "ignored";
  const auto bag = WriteSampleBag(dir / "r.mcap", options, 20);
  const McapReader reader = McapReader::Open(dir / "r.mcap");
  EXPECT_EQ(reader.header().profile, "ros2");
  for (const auto& [id, channel] : reader.channels()) {
    EXPECT_EQ(channel.message_encoding, "cdr");
    const Schema& schema = reader.schemas().at(channel.schema_id);
    EXPECT_EQ(schema.encoding, "ros2msg");
    EXPECT_EQ(schema.name.find("/msg/"), schema.name.find('/'));
    EXPECT_FALSE(ParseOfferedQosProfiles(channel.metadata.at("offered_qos_profiles")).empty());
    EXPECT_EQ(channel.metadata.count("topic_type_hash"), 1u);
  }
  const auto metadata = reader.ReadMetadata();
  ASSERT_EQ(metadata.size(), 1u);
  EXPECT_EQ(metadata[0].name, "rosbag2");
  EXPECT_EQ(metadata[0].metadata.at("ROS_DISTRO"), "humble");
  // Sequence numbers count per topic.
  for (const auto& m : ReadAll(reader)) EXPECT_LT(m.sequence, 7u);
  Ros2BagWriter writer(dir / "dup.mcap", McapWriterOptions{});
  writer.AddTopic("/a", "std_msgs/msg/Empty", "", {});
  EXPECT_THROW(writer.AddTopic("/a", "std_msgs/msg/Empty", "", {}), std::invalid_argument);
}

// A writer that joins a recorded topic later: the channel keeps the first offers (MCAP channel
// records are immutable), the "offered_qos_profiles" record has every writer's of that topic.
TEST(Ros2BagWriter, LateWritersOffersGoIntoTheOfferedQosRecord) {
  TempDir dir;
  RecordedQos first;
  RecordedQos late;
  late.reliability = RecordedQos::Reliability::kBestEffort;
  late.deadline_ns = 250'000'000;
  {
    Ros2BagWriter writer(dir / "late.mcap", McapWriterOptions{});
    const ChannelId grown = writer.AddTopic("/a", "std_msgs/msg/Empty", "", {first});
    writer.AddTopic("/b", "std_msgs/msg/Empty", "", {first});
    writer.AddOfferedQos(grown, late);
    EXPECT_THROW(writer.AddOfferedQos(99, late), std::invalid_argument);
    writer.Close();
  }
  const McapReader reader = McapReader::Open(dir / "late.mcap");
  for (const auto& [id, channel] : reader.channels()) {
    EXPECT_EQ(ParseOfferedQosProfiles(channel.metadata.at(kOfferedQosKey)),
              std::vector<RecordedQos>{first});
    const auto all = ParseOfferedQosProfiles(OfferedQosYamlOf(reader, channel));
    if (channel.topic == "/a") {
      EXPECT_EQ(all, (std::vector<RecordedQos>{first, late}));
    } else {
      EXPECT_EQ(all, std::vector<RecordedQos>{first});
    }
  }
  const auto metadata = reader.ReadMetadata();
  ASSERT_EQ(metadata.size(), 2u);
  EXPECT_EQ(metadata[1].name, kOfferedQosMetadataName);
  EXPECT_EQ(metadata[1].metadata.size(), 1u);  // only the topic that grew
}

}  // namespace
}  // namespace overwatch::bag::test
