// DDS end to end: the whole lab mission through deploy/launch_sim.sh (world, map server, both
// robots' bridges and behaviors as separate processes) with both robots on Fast DDS, both on
// Cyclone DDS, and mixed; and with malformed messages injected on a robot's line.
//
#include <cmath>
#include <fstream>

#include "e2e_common.hpp"
#include "e2e_mission.hpp"
#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/report/behavior_log.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

class E2eMission : public ::testing::TestWithParam<std::pair<int, std::string>> {};

TEST_P(E2eMission, LabSucceeds) {
  TempDir dir;
  ShmJanitor janitor;
  const auto& [domain, vendors] = GetParam();
  auto launch = LaunchSim(dir, domain, vendors);
  ExpectSuccessfulMission(dir, *launch, vendors);
}

std::string CaseName(const ::testing::TestParamInfo<std::pair<int, std::string>>& info) {
  return info.param.second == "r4=fastdds,r5=fastdds" ? "BothFastDds" : "BothCyclone";
}

// The default deployment (launch_sim.sh on its defaults: Fast DDS, loopback) runs in CI.
// The mixed lab mission (r4 on Fast DDS, r5 on Cyclone DDS) is covered by the recorded-mission
// test, overwatch_cli's CliMissionBag (domain 63): the same launch_sim run, recorded and checked.
INSTANTIATE_TEST_SUITE_P(Vendors, E2eMission,
                         ::testing::Values(std::make_pair(220, "r4=fastdds,r5=fastdds")), CaseName);
// All on Cyclone DDS: passes, but whole Cyclone lab missions already run in CI
// (E2eSecure.../Cyclone, E2eNetns...OnCyclone, and the trio kill test), so it is opt-in for CI's
// time budget: overwatch_nodes_e2e_test --gtest_also_run_disabled_tests
// --gtest_filter='DISABLED_Vendors/*'.
INSTANTIATE_TEST_SUITE_P(DISABLED_Vendors, E2eMission,
                         ::testing::Values(std::make_pair(221, "r4=cyclonedds,r5=cyclonedds")),
                         CaseName);

// Texts an outside participant puts on r5's line; each must parse as UNKNOWN.
const std::vector<std::string> kGarbage = {
    "MOVING banana", "BEARING 9999", "DANGER 1 2 3", "\x01\x02\x7f binary", "", "READY -3",
    "WATCHING 1 extra words", "stopped"};

TEST(E2eBadInput, MalformedMessagesOnARobotsLineAreUnknownAndTheMissionGoesOn) {
  for (const std::string& text : kGarbage) {
    ASSERT_EQ(protocol::ParseMessage(text).type, protocol::MessageType::kUnknown) << text;
  }
  TempDir dir;
  ShmJanitor janitor;
  constexpr int kDomain = 223;
  auto launch = LaunchSim(dir, kDomain, "r4=fastdds,r5=cyclonedds");
  const dds::Participant p = TestParticipant(kDomain, dds::Vendor::kCycloneDds);
  // The behaviors request a 1 s liveliness lease on their companion's line; an outside writer
  // must offer one no longer (behavior_node.hpp), or it never matches.
  dds::Writer<msgs::RobotMessage> intruder(
      p, dds::topics::Message("r5"),
      dds::QosProfile::Messages().WithLivelinessLease(std::chrono::milliseconds(1000)));
  // Inject one every 2 s of wall time while the mission runs, numbered far above r5's own.
  std::uint32_t number = 1000000;
  std::size_t injected = 0;
  WaitUntil([&] {
    msgs::RobotMessage m;
    m.sender = "r5";
    m.text = kGarbage[injected % kGarbage.size()];
    m.number = number++;
    intruder.Write(m);
    ++injected;
    return launch->Poll().has_value();
  }, kMissionDeadline, milliseconds(2000));
  ExpectSuccessfulMission(dir, *launch, "r4=fastdds,r5=cyclonedds");
  // r4 received the garbage (its log keeps every sample taken from r5's line).
  const report::BehaviorLog log = report::ReadBehaviorLog(dir / "out/r4_behavior.jsonl");
  int garbage_seen = 0;
  for (const auto& rec : log.received) {
    if (rec.message.number >= 1000000) {
      ++garbage_seen;
      EXPECT_EQ(protocol::ParseMessage(rec.message.text).type, protocol::MessageType::kUnknown);
    }
  }
  EXPECT_GT(garbage_seen, 0) << injected << " injected";
}

}  // namespace
}  // namespace overwatch::nodes::testing
