// A recorded mission (issue 15): the whole lab mission through deploy/launch_sim.sh --record
// (r4 on Fast DDS, r5 on Cyclone DDS, domain 63), the nodes of overwatch_nodes and the recorder
// `overwatch bag record --all --exclude image_raw` of this build (the camera frames would be
// ~99 % of ~600 MiB and most of the test's time). The mission succeeds as E2eMission's do, and
// the bag holds every other topic of every node (clock, each robot's sensors, pan-tilt states,
// commands and message line, the map server's topics) and no camera frame, with the generated
// ros2msg schemas and type hashes, counts that agree with the sensor rates over the report's
// sim time, log times in order; npm's @mcap/core (an independent implementation) reads every
// record, CRC and index of it and every message, the same as ours (compared by SHA-256). This
// is CI's mixed-vendor lab mission: E2eMission runs only the single-vendor ones.
#include <gtest/gtest.h>
#include <openssl/sha.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "bag_test_support.hpp"
#include "bag_types.hpp"
#include "e2e_common.hpp"
#include "e2e_mission.hpp"
#include "mcap_core_runner.hpp"
#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::cli {
namespace {

namespace fs = std::filesystem;
using nodes::testing::TempDir;

constexpr int kDomain = 63;
constexpr const char* kVendors = "r4=fastdds,r5=cyclonedds";

// Topic -> the rate (Hz of sim time) its publisher samples at, 0 for event-driven topics
// (docs/deployment.md): the topics every node of the lab mission publishes.
std::map<std::string, double> ExpectedTopics() {
  // /map/position: each bridge's odometry and compass reports, 20 Hz each.
  std::map<std::string, double> t{{"/clock", 0}, {"/map", 0}, {"/map/position", 80}};
  for (const std::string r : {"/r4", "/r5"}) {
    t[r + "/cmd_vel"] = 20;  // each behavior tick, plus repeats between ticks
    t[r + "/message"] = 0;
    t[r + "/odom"] = 20;
    t[r + "/compass"] = 20;
    t[r + "/sonar"] = 10;
    t[r + "/scan"] = 5;
    t[r + "/camera/left/pan_tilt/state"] = 10;
    t[r + "/camera/right/pan_tilt/state"] = 10;
  }
  return t;
}

bag::Bytes Sha256(const bag::Bytes& data) {
  bag::Bytes out(SHA256_DIGEST_LENGTH);
  SHA256(data.data(), data.size(), out.data());
  return out;
}

TEST(CliMissionBag, LaunchSimRecordsTheWholeMissionAndMcapCoreReadsEveryMessage) {
  TempDir dir;
  nodes::testing::ShmJanitor janitor;
  // launch_sim runs `overwatch bag record`: this build's tool, under that name.
  fs::create_directories(dir / "bin");
  fs::create_symlink(OVERWATCH_CLI_TOOL, dir / "bin/overwatch");
  const std::string file = dir / "mission.mcap";
  auto launch = nodes::testing::LaunchSim(dir, kDomain, kVendors, {"--record", file, "--record-exclude", "image_raw"}, dir / "bin");
  // (launch_sim's report step runs overwatch_deploy_report from PATH: the sourced install.)
  ASSERT_NO_FATAL_FAILURE(nodes::testing::ExpectSuccessfulMission(dir, *launch, kVendors));
  EXPECT_NE(launch->Log().find("recording every topic but /image_raw/ into " + file), std::string::npos) << launch->Log();
  const double sim_s = nodes::testing::Report(dir).at("sim_time_s").get<double>();
  ASSERT_GT(sim_s, 10.0);

  const bag::McapReader reader = bag::McapReader::Open(file);
  ASSERT_TRUE(reader.indexed()) << "the recorder closed the bag on launch_sim's SIGTERM";
  EXPECT_EQ(reader.header().profile, "ros2");
  std::map<std::string, const bag::Channel*> by_topic;
  for (const auto& [id, ch] : reader.channels()) by_topic[ch.topic] = &ch;

  // Every node's topics, each with its type's generated schema and the offered QoS.
  bag::test::SampleBag expected;
  for (const auto& [topic, ch] : by_topic) {
    const bag::Schema& schema = reader.schemas().at(ch->schema_id);
    const std::string text(schema.data.begin(), schema.data.end());
    EXPECT_EQ(schema.encoding, "ros2msg") << topic;
    ASSERT_TRUE(Ros2Definition(schema.name).has_value()) << topic << ": " << schema.name;
    EXPECT_EQ(text, *Ros2Definition(schema.name)) << topic;
    EXPECT_EQ(ch->message_encoding, "cdr") << topic;
    const auto qos = bag::ParseOfferedQosProfiles(ch->metadata.at(bag::kOfferedQosKey));
    EXPECT_FALSE(qos.empty()) << topic;
    EXPECT_EQ(ch->metadata.at(bag::kTypeHashKey), Ros2TypeHash(schema.name).value_or("?")) << topic;
    EXPECT_EQ(topic.find("image_raw"), std::string::npos) << topic << ": excluded, yet recorded";
    expected.topics.push_back({topic, schema.name, text, qos, ch->metadata.at(bag::kTypeHashKey)});
  }
  const std::map<std::string, std::string> types{
      {"/clock", "rosgraph_msgs/msg/Clock"},           {"/map", "nav_msgs/msg/OccupancyGrid"},
      {"/r4/cmd_vel", "geometry_msgs/msg/Twist"},      {"/r5/odom", "nav_msgs/msg/Odometry"},
      {"/r5/scan", "sensor_msgs/msg/LaserScan"}};
  for (const auto& [topic, type] : types) {
    ASSERT_EQ(by_topic.count(topic), 1u) << topic;
    EXPECT_EQ(reader.schemas().at(by_topic[topic]->schema_id).name, type) << topic;
  }

  // Counts: every topic there with messages; a sampled topic at its rate over the sim time
  // (best-effort topics may lose a few on loopback; the recorder joins before sim time starts).
  const auto& counts = reader.statistics().channel_message_counts;
  for (const auto& [topic, rate] : ExpectedTopics()) {
    ASSERT_EQ(by_topic.count(topic), 1u) << topic << " not recorded";
    const double n = static_cast<double>(counts.at(by_topic[topic]->id));
    EXPECT_GT(n, 0) << topic;
    if (rate > 0 && topic.find("cmd_vel") == std::string::npos) {
      EXPECT_GE(n, 0.8 * rate * sim_s) << topic << " for " << sim_s << " s sim";
      EXPECT_LE(n, 1.1 * rate * sim_s + 10) << topic << " for " << sim_s << " s sim";
    }
    ::testing::Test::RecordProperty("count" + topic, std::to_string(static_cast<long>(n)));
  }
  // cmd_vel: a behavior ticks at 20 Hz until its mission is done (before the run ends), and
  // repeats its command every 100 ms of wall time between ticks.
  const double wall_s = nodes::testing::Report(dir).at("wall_time_s").get<double>();
  for (const std::string topic : {"/r4/cmd_vel", "/r5/cmd_vel"}) {
    const double n = static_cast<double>(counts.at(by_topic[topic]->id));
    EXPECT_GE(n, 0.5 * 20 * sim_s) << topic << " for " << sim_s << " s sim";
    EXPECT_LE(n, 20 * sim_s + 10 * wall_s + 50) << topic << " for " << sim_s << " s sim, " << wall_s << " s wall";
  }

  // Our reader: every message, log times in order; kept as SHA-256 for @mcap/core's check.
  auto cursor = reader.Messages();
  bag::Timestamp last = 0;
  while (auto view = cursor.Next()) {
    EXPECT_GE(view->message.log_time, last);
    last = view->message.log_time;
    expected.messages.push_back({view->channel->topic, view->message.log_time, view->message.publish_time,
                                 view->message.sequence, Sha256(view->message.data)});
  }
  EXPECT_EQ(expected.messages.size(), reader.statistics().message_count);
  ::testing::Test::RecordProperty("messages", std::to_string(expected.messages.size()));
  ::testing::Test::RecordProperty("bag_mib", std::to_string(fs::file_size(file) >> 20));

  std::ofstream(dir / "expected.json") << bag::test::ExpectedJson(expected, "zstd", "jazzy",
                                                                  bag::test::MessageData::kSha256);
  const bag::test::CommandResult check =
      bag::test::Node("validate.cjs", file + " " + (dir / "expected.json"));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_EQ(check.output.rfind("OK ", 0), 0u) << check.output;
  EXPECT_TRUE(janitor.Leftovers().empty());
}

}  // namespace
}  // namespace overwatch::cli
