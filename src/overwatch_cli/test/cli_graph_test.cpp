// The CLI against real participants of both vendors, on domain 69: node list/info and topic
// list/info/hz from each vendor see the other vendor's nodes (Jazzy and Humble Gid layouts
// side by side), an incompatible QoS pair is flagged naming the policy, a bad topic or node is
// one line and exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <sstream>
#include <thread>
#include <vector>

#include "overwatch/cli/ros_cli.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "process_harness.hpp"

namespace overwatch::cli {
namespace {

constexpr int kDomain = 69;  // the ROS 2 interop block, 60-69

struct CliRun {
  int code;
  std::string out, err;
};

CliRun Cli(dds::Vendor vendor, std::vector<std::string> args) {
  setenv("OVERWATCH_DDS", std::string(dds::to_string(vendor)).c_str(), 1);
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  args.insert(args.begin(), "overwatch");
  args.insert(args.end(), {"--spin-time", "1.5"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  const int code = RunRosCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

dds::ParticipantOptions Node(dds::Vendor vendor, const std::string& name, dds::RosDistro distro) {
  dds::ParticipantOptions o;
  o.vendor = vendor;
  o.domain_id = kDomain;
  o.name = name;
  o.ros_node = dds::RosNodeFromParticipantName(name);
  o.ros_distro = distro;
  return o;
}

bool Has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// Runs the command until its output has every one of `wanted`, for at most 30 s (the nodes are
// new: discovery on a loaded machine may take longer than one spin time).
CliRun CliUntil(dds::Vendor vendor, const std::vector<std::string>& args,
                const std::vector<std::string>& wanted) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  CliRun r{};
  do {
    r = Cli(vendor, args);
    if (std::all_of(wanted.begin(), wanted.end(), [&](const std::string& w) { return Has(r.out, w); })) break;
  } while (std::chrono::steady_clock::now() < deadline);
  return r;
}

TEST(CliGraph, BothVendorsSeeEachOthersNodesTopicsAndRates) {
  const nodes::testing::ShmJanitor janitor;  // Fast DDS's port files of the CLI's participants
  const dds::Participant bridge(Node(dds::Vendor::kFastDds, "r4/bridge", dds::RosDistro::kJazzy));
  const dds::Participant world(Node(dds::Vendor::kCycloneDds, "world", dds::RosDistro::kHumble));
  dds::Writer<msgs::Odometry> odom(bridge, "rt/r4/odom", dds::QosProfile::SensorData());
  dds::Reader<msgs::Twist> cmd(bridge, "rt/r4/cmd_vel", dds::QosProfile::CommandReader());
  dds::Writer<msgs::Clock> clock(world, "rt/clock", dds::QosProfile::Clock());
  // A best-effort commander: the reliable reader does not match it.
  dds::Writer<msgs::Twist> lossy(world, "rt/r4/cmd_vel", dds::QosProfile::SensorData());
  std::atomic<bool> stop{false};
  std::thread ticker([&] {
    msgs::Clock c;
    while (!stop) {
      clock.Write(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the 20 Hz being measured
    }
  });
  struct Joiner {
    std::atomic<bool>& stop;
    std::thread& thread;
    ~Joiner() {
      stop = true;
      thread.join();
    }
  } joiner{stop, ticker};

  for (const dds::Vendor v : {dds::Vendor::kFastDds, dds::Vendor::kCycloneDds}) {
    SCOPED_TRACE(std::string(dds::to_string(v)));
    CliRun r = CliUntil(v, {"node", "list"}, {"/r4/bridge\n", "/world\n"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(Has(r.out, "/r4/bridge\n")) << r.out;
    EXPECT_TRUE(Has(r.out, "/world\n")) << r.out;

    // Each query is repeated until its output is complete: the reader and writer GIDs of a
    // node, and each endpoint of a topic, are discovered separately, after the node itself.
    r = CliUntil(v, {"node", "info", "/r4/bridge"}, {"/r4/cmd_vel: geometry_msgs", "/r4/odom: nav_msgs"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(Has(r.out, "  Subscribers:\n    /r4/cmd_vel: geometry_msgs/msg/Twist\n")) << r.out;
    EXPECT_TRUE(Has(r.out, "  Publishers:\n    /r4/odom: nav_msgs/msg/Odometry\n")) << r.out;
    EXPECT_TRUE(Has(r.out, "eProsima Fast DDS")) << r.out;

    r = CliUntil(v, {"topic", "list", "-t"}, {"/clock [", "/r4/odom ["});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(Has(r.out, "/clock [rosgraph_msgs/msg/Clock]\n")) << r.out;
    EXPECT_TRUE(Has(r.out, "/r4/odom [nav_msgs/msg/Odometry]\n")) << r.out;
    EXPECT_FALSE(Has(r.out, "ros_discovery_info")) << r.out;

    r = CliUntil(v, {"topic", "info", "rt/r4/cmd_vel", "-v"},
                 {"Publisher count: 1\n", "Subscription count: 1\n", "policy reliability"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(Has(r.out, "Publisher count: 1\n")) << r.out;
    EXPECT_TRUE(Has(r.out, "Node name: bridge\nNode namespace: /r4\n")) << r.out;
    EXPECT_TRUE(Has(r.out, "Vendor: Eclipse Cyclone DDS")) << r.out;
    EXPECT_TRUE(Has(r.out, "policy reliability")) << r.out;
    // Each endpoint's REP-2011 hash from its USER_DATA: Jazzy's published Twist value, twice.
    const std::string hashed = "Topic type: geometry_msgs/msg/Twist\nTopic type hash: "
                               "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a\n";
    EXPECT_NE(r.out.find(hashed), r.out.rfind(hashed)) << r.out;
    EXPECT_TRUE(Has(r.out, hashed)) << r.out;

    r = Cli(v, {"topic", "hz", "/clock", "--duration", "2.5"});
    EXPECT_EQ(r.code, 0) << r.err;
    const auto at = r.out.rfind("average rate: ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const double hz = std::stod(r.out.substr(at + 14));
    EXPECT_GT(hz, 12.0) << r.out;  // 20 Hz, on a loaded 2-core machine
    EXPECT_LT(hz, 22.0) << r.out;

    r = Cli(v, {"node", "info", "/r4/nobody"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "overwatch node: node info: /r4/nobody: no such node on domain 69\n");
    r = Cli(v, {"topic", "info", "/nothing/here"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "overwatch topic: topic info: /nothing/here: no such topic on domain 69\n");
  }
}

}  // namespace
}  // namespace overwatch::cli
