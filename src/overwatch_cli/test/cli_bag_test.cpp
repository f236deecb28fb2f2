// `bag record` and `bag play` as processes, against real participants of both vendors
// (domains 60 and 61):
// - a Cyclone DDS recorder started with --all before any writer exists records the topics of
//   a Fast DDS and a Cyclone DDS participant as they appear (late joiners), and the offer of a
//   writer that joins a topic it already records (offered_qos_profiles lists both); SIGINT closes the
//   bag: every sample is there, byte for byte as a raw reader received it, with the offered QoS,
//   the generated ros2msg schema, publish time = header stamp; npm's @mcap/core (an independent
//   implementation) reads every record, CRC, index and message of it;
// - a Fast DDS player replays that bag into a Cyclone DDS map server on another domain, which
//   rebuilds the map the recorded position reports and sonar rings describe.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <map>

#include "bag_test_support.hpp"
#include "bag_types.hpp"
#include "mcap_core_runner.hpp"
#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/raw.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "process_harness.hpp"

namespace overwatch::cli {
namespace {

using std::chrono::milliseconds;
using nodes::testing::Child;
using nodes::testing::WaitUntil;
namespace fs = std::filesystem;

constexpr int kRecordDomain = 60;
constexpr int kPlayDomain = 61;
constexpr int kEchoDomain = 62;
constexpr int kRounds = 40;
constexpr int kFrontSonar = 8;  // ATRV-Jr ring: body (0.40, 0), along +x
constexpr double kEchoM = 2.0;
constexpr double kResolutionM = 0.05;
const Pose2D kPose{1.0, 2.0, 0.0};  // r1, facing +x

const robot::RobotConfig& AtrvJr() {
  static const robot::RobotConfig config = robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  return config;
}

std::map<std::string, std::string> Env(dds::Vendor vendor, int domain) {
  return {{"OVERWATCH_DDS", std::string(dds::to_string(vendor))},
          {"ROS_DOMAIN_ID", std::to_string(domain)}};
}

dds::ParticipantOptions TestParticipant(dds::Vendor vendor, int domain) {
  dds::ParticipantOptions o;
  o.vendor = vendor;
  o.domain_id = domain;
  o.name = "bag_test";
  return o;
}

bool LogHas(const Child& c, const std::string& what) { return c.Log().find(what) != std::string::npos; }

// The grid cell at a world point (extent 0,0,10,10).
int Cell(const cv::Mat& grid, const Eigen::Vector2d& p, int dx = 0, int dy = 0) {
  const int col = static_cast<int>(std::floor(p.x() / kResolutionM)) + dx;
  const int row = static_cast<int>(std::floor(p.y() / kResolutionM)) + dy;
  if (col < 0 || row < 0 || col >= grid.cols || row >= grid.rows) return -2;
  return grid.at<std::int8_t>(row, col);
}

// A point `along_m` down r1's front sonar beam (from the transducer).
Eigen::Vector2d OnBeam(double along_m) {
  return kPose.position() +
         (AtrvJr().sonar.mounts[kFrontSonar].x_m + along_m) * Eigen::Vector2d(1.0, 0.0);
}

// Empty when the grid shows the beam: occupied at the echo, free before it.
std::string CheckGrid(const msgs::OccupancyGrid& msg) {
  const std::optional<cv::Mat> grid = dds::ToGridMat(msg);
  if (!grid || grid->cols != 200 || grid->rows != 200) return "not a 200 x 200 grid";
  int hit = -1;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) hit = std::max(hit, Cell(*grid, OnBeam(kEchoM), dx, dy));
  }
  if (hit <= 50) return "hit not occupied (" + std::to_string(hit) + ")";
  for (double along : {0.4, 1.0, 1.6}) {
    const int v = Cell(*grid, OnBeam(along));
    if (v < 0 || v >= 50) return "beam at " + std::to_string(along) + " m is " + std::to_string(v);
  }
  return "";
}

struct Published {
  std::vector<std::int64_t> sonar_stamps;
  std::vector<bag::Bytes> sonar_bytes;  // as a raw reader received them
};

// Phase 1: the writers appear after the recorder started; kRounds of each.
Published PublishMission(const Child& recorder) {
  const dds::Participant fast(TestParticipant(dds::Vendor::kFastDds, kRecordDomain));
  const dds::Participant cyclone(TestParticipant(dds::Vendor::kCycloneDds, kRecordDomain));
  const dds::Participant raw(TestParticipant(dds::Vendor::kFastDds, kRecordDomain));
  dds::Writer<msgs::Twist> cmd(fast, "rt/r1/cmd_vel", dds::QosProfile::Commands());
  const dds::QosProfile reliable = dds::QosProfile::Ros2Default();
  dds::Writer<msgs::PositionReport> positions(cyclone, std::string(dds::topics::kMapPositions), reliable);
  dds::Writer<msgs::SonarRing> sonar(cyclone, dds::topics::Sonar("r1"), reliable);
  dds::RawReader sonar_raw(raw, dds::topics::Sonar("r1"), "overwatch_msgs::msg::dds_::SonarRing_",
                           reliable.WithHistory(dds::History::kKeepLast, 1000));
  EXPECT_TRUE(WaitUntil(
      [&] {
        return LogHas(recorder, "subscribed to /r1/cmd_vel") && LogHas(recorder, "subscribed to /map/position") &&
               LogHas(recorder, "subscribed to /r1/sonar");
      },
      milliseconds(20000)))
      << recorder.Log();
  EXPECT_TRUE(sonar_raw.WaitForWriters(1, milliseconds(10000)));
  EXPECT_TRUE(sonar.WaitForReaders(2, milliseconds(10000)));
  // A second sonar writer, on the other vendor with its own offer (a 2 s deadline), joins the
  // topic after the recorder took it up; it writes nothing (the counts below stay exact).
  const dds::Writer<msgs::SonarRing> late_sonar(fast, dds::topics::Sonar("r1"),
                                                reliable.WithDeadline(std::chrono::seconds(2)));
  EXPECT_TRUE(WaitUntil([&] { return LogHas(recorder, "/r1/sonar: a writer joined"); }, milliseconds(10000)))
      << recorder.Log();
  Published out;
  robot::SonarRing ranges;
  ranges.fill(std::nan(""));
  ranges[kFrontSonar] = kEchoM;
  for (int i = 0; i < kRounds; ++i) {
    const std::int64_t stamp = 1'000'000'000'000 + i * 50'000'000LL;
    cmd.Write(dds::ToMsg(Twist2D{0.1 * i, 0.0}));
    positions.Write(dds::ToMsg(map::PositionReport{"r1", map::PositionSource::kOdometry, stamp, kPose}));
    sonar.Write(dds::ToMsg(ranges, AtrvJr().sonar, dds::MakeHeader(stamp, "r1/base_link")));
    out.sonar_stamps.push_back(stamp);
    std::this_thread::sleep_for(milliseconds(20));  // a 50 Hz publisher (pacing, not a wait)
  }
  EXPECT_TRUE(WaitUntil(
      [&] {
        for (dds::RawSample& s : sonar_raw.Take()) out.sonar_bytes.push_back(std::move(s.data));
        return out.sonar_bytes.size() == kRounds;
      },
      milliseconds(10000)));
  return out;
}

TEST(CliBag, RecordsLateJoinersOfBothVendorsAndPlaysTheBagIntoAMapServer) {
  nodes::testing::ShmJanitor janitor;
  bag::test::TempDir dir;
  const std::string file = dir / "mission.mcap";

  // Record.
  Child recorder({OVERWATCH_CLI_TOOL, "bag", "record", "--all", "-o", file, "--progress", "0.5"},
                 Env(dds::Vendor::kCycloneDds, kRecordDomain), dir / "recorder.log");
  ASSERT_TRUE(WaitUntil([&] { return LogHas(recorder, "recording into"); }, milliseconds(15000)))
      << recorder.Log();
  const auto before_ns = std::chrono::system_clock::now().time_since_epoch().count();
  const Published published = PublishMission(recorder);
  const auto after_ns = std::chrono::system_clock::now().time_since_epoch().count();
  // Every sample reached the recorder (its progress line counts them) before Ctrl-C.
  EXPECT_TRUE(WaitUntil([&] { return LogHas(recorder, "topics, " + std::to_string(3 * kRounds) + " messages"); },
                        milliseconds(10000)))
      << recorder.Log();
  recorder.Signal(SIGINT);
  ASSERT_EQ(recorder.WaitExit(milliseconds(15000)), std::optional<int>(0)) << recorder.Log();
  EXPECT_TRUE(LogHas(recorder, std::to_string(3 * kRounds) + " messages on 3 topics")) << recorder.Log();

  // What our reader sees.
  const bag::McapReader reader = bag::McapReader::Open(file);
  EXPECT_TRUE(reader.indexed());
  EXPECT_EQ(reader.header().profile, "ros2");
  std::map<std::string, const bag::Channel*> by_topic;
  for (const auto& [id, ch] : reader.channels()) by_topic[ch.topic] = &ch;
  ASSERT_EQ(by_topic.size(), 3u);
  const std::map<std::string, std::string> types{{"/r1/cmd_vel", "geometry_msgs/msg/Twist"},
                                                 {"/map/position", "overwatch_msgs/msg/PositionReport"},
                                                 {"/r1/sonar", "overwatch_msgs/msg/SonarRing"}};
  bag::test::SampleBag expected;
  for (const auto& [topic, type] : types) {
    ASSERT_EQ(by_topic.count(topic), 1u) << topic;
    const bag::Channel& ch = *by_topic[topic];
    const bag::Schema& schema = reader.schemas().at(ch.schema_id);
    EXPECT_EQ(schema.name, type);
    EXPECT_EQ(schema.encoding, "ros2msg");
    EXPECT_EQ(std::string(schema.data.begin(), schema.data.end()), *Ros2Definition(type));
    EXPECT_EQ(ch.message_encoding, "cdr");
    EXPECT_EQ(reader.statistics().channel_message_counts.at(ch.id), static_cast<std::uint64_t>(kRounds)) << topic;
    const auto qos = bag::ParseOfferedQosProfiles(ch.metadata.at(bag::kOfferedQosKey));
    ASSERT_EQ(qos.size(), 1u) << topic;  // the offers known when the channel was written
    // Every writer's offer: the late sonar writer's too (in the offered_qos_profiles record).
    const auto all = bag::ParseOfferedQosProfiles(bag::OfferedQosYamlOf(reader, ch));
    ASSERT_EQ(all.size(), topic == "/r1/sonar" ? 2u : 1u) << topic;
    EXPECT_EQ(all[0], qos[0]) << topic;
    if (topic == "/r1/sonar") {
      EXPECT_EQ(all[0].deadline_ns, std::nullopt);  // the first writer's: Cyclone's, no deadline
      EXPECT_EQ(all[1].deadline_ns, std::optional<std::uint64_t>(2'000'000'000));  // Fast DDS's
      EXPECT_EQ(all[1].reliability, bag::RecordedQos::Reliability::kReliable);
    }
    EXPECT_EQ(qos[0].reliability, bag::RecordedQos::Reliability::kReliable) << topic;
    if (topic == "/r1/cmd_vel") {
      EXPECT_EQ(qos[0].deadline_ns, std::optional<std::uint64_t>(500'000'000));
    }
    // The hash the writers announced in USER_DATA: the generated one, Jazzy's value for Twist.
    EXPECT_EQ(ch.metadata.at(bag::kTypeHashKey), *Ros2TypeHash(type)) << topic;
    expected.topics.push_back(
        {topic, type, std::string(schema.data.begin(), schema.data.end()), qos, std::string(*Ros2TypeHash(type))});
  }
  expected.messages = bag::test::ReadAll(reader);
  std::vector<std::int64_t> sonar_publish;
  std::vector<bag::Bytes> sonar_bytes;
  bag::Timestamp last_log = 0;
  for (const auto& m : expected.messages) {
    EXPECT_GE(m.log_time, last_log);
    last_log = m.log_time;
    EXPECT_GE(static_cast<std::int64_t>(m.log_time), before_ns);
    EXPECT_LE(static_cast<std::int64_t>(m.log_time), after_ns);
    if (m.topic == "/r1/sonar") {
      sonar_publish.push_back(static_cast<std::int64_t>(m.publish_time));
      sonar_bytes.push_back(m.data);
    } else if (m.topic == "/r1/cmd_vel") {  // no header: the writer's source timestamp
      EXPECT_LE(m.publish_time, m.log_time);
      EXPECT_GE(static_cast<std::int64_t>(m.publish_time), before_ns);
    }
  }
  EXPECT_EQ(sonar_publish, published.sonar_stamps);
  EXPECT_EQ(sonar_bytes, published.sonar_bytes);

  // What @mcap/core sees: every record, CRC, index entry, and the same messages.
  std::ofstream(dir / "expected.json") << bag::test::ExpectedJson(expected, "zstd", "jazzy");
  const bag::test::CommandResult check =
      bag::test::Node("validate.cjs", file + " " + (dir / "expected.json").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_EQ(check.output.rfind("OK ", 0), 0u) << check.output;

  // Play into a map server on another domain, other vendor.
  Child server({OVERWATCH_MAP_SERVER, "--robots", "r1", "--domain", std::to_string(kPlayDomain), "--extent",
                "0,0,10,10", "--resolution", std::to_string(kResolutionM), "--publish-period", "0.5",
                "--png", dir / "map.png"},
               Env(dds::Vendor::kCycloneDds, kPlayDomain), dir / "map_server.log");
  const dds::Participant viewer(TestParticipant(dds::Vendor::kFastDds, kPlayDomain));
  dds::Reader<msgs::OccupancyGrid> grids(viewer, std::string(dds::topics::kMap), dds::QosProfile::Map());
  std::string problem = "no grid";
  // The server is up (its empty grid arrives) before the player starts: nothing played is lost.
  ASSERT_TRUE(WaitUntil([&] { return !grids.Take().empty(); }, milliseconds(15000))) << server.Log();
  Child player({OVERWATCH_CLI_TOOL, "bag", "play", file, "--delay", "2"},
               Env(dds::Vendor::kFastDds, kPlayDomain), dir / "player.log");
  EXPECT_TRUE(WaitUntil(
      [&] {
        for (const msgs::OccupancyGrid& g : grids.Take()) problem = CheckGrid(g);
        return problem.empty();
      },
      milliseconds(20000)))
      << problem << "\n" << player.Log() << "\n" << server.Log();
  EXPECT_EQ(player.WaitExit(milliseconds(15000)), std::optional<int>(0)) << player.Log();
  EXPECT_TRUE(LogHas(player, "played " + std::to_string(3 * kRounds) + " messages")) << player.Log();
  EXPECT_TRUE(LogHas(player, "/r1/cmd_vel (geometry_msgs/msg/Twist, reliable")) << player.Log();
  server.Signal(SIGTERM);
  EXPECT_EQ(server.WaitExit(milliseconds(10000)), std::optional<int>(0)) << server.Log();
}

// topic pub on one vendor, topic echo on the other: the YAML given comes back as ros2 prints it.
TEST(CliTopic, PubOnOneVendorEchoOnTheOther) {
  nodes::testing::ShmJanitor janitor;
  bag::test::TempDir dir;
  for (const auto& [pub_vendor, echo_vendor] :
       {std::pair{dds::Vendor::kCycloneDds, dds::Vendor::kFastDds},
        std::pair{dds::Vendor::kFastDds, dds::Vendor::kCycloneDds}}) {
    SCOPED_TRACE(std::string(dds::to_string(pub_vendor)));
    Child pub({OVERWATCH_CLI_TOOL, "topic", "pub", "/r1/sonar", "overwatch_msgs/SonarRing",
               "{header: {stamp: {sec: 3, nanosec: 5}, frame_id: r1/base_link}, max_range: 5, ranges: [1.5, 2.25]}",
               "--rate", "10"},
              Env(pub_vendor, kEchoDomain), dir / "pub.log");
    for (const bool csv : {false, true}) {
      std::vector<std::string> args{OVERWATCH_CLI_TOOL, "topic", "echo", "/r1/sonar", "--once", "--spin-time", "10"};
      if (csv) args.push_back("--csv");
      Child echo(args, Env(echo_vendor, kEchoDomain), dir / "echo.log");
      ASSERT_EQ(echo.WaitExit(milliseconds(20000)), std::optional<int>(0)) << echo.Log() << pub.Log();
      std::string yaml_ranges = "- 1.5\n- 2.25\n", csv_ranges = "1.5,2.25";
      for (int i = 2; i < 17; ++i) {  // the ring's 17 entries: those not given are 0
        yaml_ranges += "- 0.0\n";
        csv_ranges += ",0.0";
      }
      EXPECT_EQ(echo.Log(), csv ? "3,5,r1/base_link,0.0,0.0,5.0," + csv_ranges + "\n"
                                : "header:\n  stamp:\n    sec: 3\n    nanosec: 5\n  frame_id: r1/base_link\n"
                                  "field_of_view: 0.0\nmin_range: 0.0\nmax_range: 5.0\nranges:\n" +
                                      yaml_ranges + "---\n");
    }
    pub.Signal(SIGINT);
    EXPECT_EQ(pub.WaitExit(milliseconds(10000)), std::optional<int>(0)) << pub.Log();
    EXPECT_TRUE(LogHas(pub, "publishing #1: 3,5,r1/base_link")) << pub.Log();
  }
}

}  // namespace
}  // namespace overwatch::cli
