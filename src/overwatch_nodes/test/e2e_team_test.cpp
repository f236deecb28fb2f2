// DDS end to end with a team of three (config/arenas/trio.yaml) through deploy/launch_sim.sh:
// every robot's bridge and behavior (--team: the two others) as separate processes.
// - Mixed vendors (r4 Fast DDS, r5 Cyclone DDS, r6 Fast DDS) succeed: every robot at END, no
//   collision, at most one robot moving at a time (max_movers 1).
// - One robot's behavior SIGKILLed by PID mid-mission (the mover while it bounds; a watcher, opt-in
//   for the CI budget):
//   the other two leave it out of the order, reach END and end MISSION_DONE; nobody collides
//   and no two robots move at once. Those runs are all on Cyclone DDS, which keeps nothing in
//   /dev/shm: a killed process leaves no shared memory behind for the host tests' leftover
//   checks, so they may run beside any other test.
// Domain ids 40-42. Seed 8: the shortest of trio's seeds 1-8 in process (163 s sim; 163-274 s),
// chosen for the CI budget only (at OW_E2E_RTF, default 2: ~1.5 min of wall time a mission).
#include <csignal>
#include <cstdio>
#include <set>

#include "e2e_common.hpp"
#include "e2e_mission.hpp"
#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

const std::vector<std::string> kTrio{"r4", "r5", "r6"};

std::unique_ptr<Child> LaunchTrio(const TempDir& dir, int domain, const std::string& vendors) {
  return LaunchSim(dir, domain, vendors,
                   {"--arena", SourceRoot() + "/config/arenas/trio.yaml", "--seed", "8"});
}

// The PID of robot's overwatch_behavior on this domain; -1 if none.
pid_t BehaviorPid(int domain, const std::string& robot) {
  const std::string wanted = std::string("--robot") + '\0' + robot + '\0';
  for (const pid_t pid : NodesOnDomain(domain)) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
    const std::string cmdline((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    if (cmdline.find("overwatch_behavior") != std::string::npos &&
        cmdline.find(wanted) != std::string::npos) {
      return pid;
    }
  }
  return -1;
}

// Every robot in `at_end` reached its endpoint and ended MISSION_DONE; nobody collided; never
// two robots moving at once.
void ExpectTeamOutcome(const nlohmann::json& r, const std::set<std::string>& at_end) {
  EXPECT_EQ(r.at("max_movers").get<int>(), 1);
  for (const std::string& robot : kTrio) {
    const nlohmann::json& o = r.at("robots").at(robot);
    EXPECT_EQ(o.at("collisions").get<int>(), 0) << robot;
    if (!at_end.count(robot)) continue;
    EXPECT_TRUE(o.at("reached_endpoint").get<bool>()) << robot;
    EXPECT_EQ(r.at("deployment").at("behavior_end").at(robot), "MISSION_DONE") << robot;
  }
  ::testing::Test::RecordProperty("sim_time_s", std::to_string(r.at("sim_time_s").get<double>()));
  ::testing::Test::RecordProperty("wall_time_s", std::to_string(r.at("wall_time_s").get<double>()));
  std::printf("[ figures  ] sim %.1f s, wall %.1f s, max_movers %d\n",
              r.at("sim_time_s").get<double>(), r.at("wall_time_s").get<double>(),
              r.at("max_movers").get<int>());
}

TEST(E2eTeam, TrioWithMixedVendorsSucceeds) {
  TempDir dir;
  ShmJanitor janitor;
  const std::string vendors = "r4=fastdds,r5=cyclonedds,r6=fastdds";
  auto launch = LaunchTrio(dir, 40, vendors);
  const std::optional<int> code = launch->WaitExit(kMissionDeadline);
  ASSERT_TRUE(code.has_value()) << "mission still running:\n" << launch->Log();
  EXPECT_EQ(*code, 0) << launch->Log();
  const nlohmann::json r = Report(dir);
  EXPECT_TRUE(r.at("success").get<bool>()) << r.at("failures").dump();
  EXPECT_GT(r.at("messages").at("received").get<int>(), 0);
  EXPECT_EQ(r.at("deployment").at("vendors").at("r5"), "cyclonedds");
  ExpectTeamOutcome(r, {kTrio.begin(), kTrio.end()});
  ::testing::Test::RecordProperty("vendors", vendors);
}

enum class Victim { kMover, kWatcher };

class E2eTeamKill : public ::testing::TestWithParam<std::pair<int, Victim>> {};

TEST_P(E2eTeamKill, TheOtherTwoReachEnd) {
  TempDir dir;
  ShmJanitor janitor;
  const auto [domain, victim_role] = GetParam();
  auto launch = LaunchTrio(dir, domain, "r4=cyclonedds,r5=cyclonedds,r6=cyclonedds");
  const dds::Participant p = TestParticipant(domain, dds::Vendor::kCycloneDds);
  std::vector<std::unique_ptr<dds::Reader<msgs::RobotMessage>>> lines;
  for (const std::string& robot : kTrio) {
    lines.push_back(std::make_unique<dds::Reader<msgs::RobotMessage>>(
        p, dds::topics::Message(robot), dds::QosProfile::Messages()));
  }
  // Mid-mission: a robot bounds in turn 1 or later (the first hand-off is done). The victim is
  // that mover, or the watcher with the first name among the other two.
  std::string mover;
  ASSERT_TRUE(WaitUntil([&] {
    for (std::size_t i = 0; i < kTrio.size(); ++i) {
      for (const msgs::RobotMessage& m : lines[i]->Take()) {
        const protocol::ParsedMessage parsed = protocol::ParseMessage(m.text);
        if (parsed.type == protocol::MessageType::kMoving && parsed.argument &&
            *parsed.argument >= 1) {
          mover = kTrio[i];
        }
      }
    }
    return !mover.empty() || launch->Poll().has_value();
  }, kMissionDeadline, milliseconds(50))) << launch->Log();
  ASSERT_FALSE(mover.empty()) << "the mission ended before a second bound:\n" << launch->Log();
  std::string victim = mover;
  if (victim_role == Victim::kWatcher) victim = mover == "r4" ? "r5" : "r4";
  const pid_t pid = BehaviorPid(domain, victim);
  ASSERT_GT(pid, 0) << victim << "'s behavior not found";
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  std::printf("[ figures  ] killed %s's behavior (pid %d) while %s bounded\n", victim.c_str(),
              static_cast<int>(pid), mover.c_str());

  const std::optional<int> code = launch->WaitExit(kMissionDeadline);
  ASSERT_TRUE(code.has_value()) << "mission still running:\n" << launch->Log();
  const nlohmann::json r = Report(dir);
  std::set<std::string> survivors(kTrio.begin(), kTrio.end());
  survivors.erase(victim);
  ExpectTeamOutcome(r, survivors);
  EXPECT_FALSE(r.at("robots").at(victim).at("reached_endpoint").get<bool>());
  EXPECT_TRUE(r.at("deployment").at("behavior_end").at(victim).is_null());  // killed: no end
  EXPECT_EQ(*code, 1) << "the mission fails (one robot did not finish):\n" << launch->Log();
  ::testing::Test::RecordProperty("victim", victim);
}

std::string KillName(const ::testing::TestParamInfo<std::pair<int, Victim>>& info) {
  return info.param.second == Victim::kMover ? "Mover" : "Watcher";
}

INSTANTIATE_TEST_SUITE_P(Trio, E2eTeamKill, ::testing::Values(std::make_pair(41, Victim::kMover)),
                         KillName);
// The watcher's case: passes too (docs/reliability.md), but a third trio mission is over the CI
// budget; run it with --gtest_also_run_disabled_tests (ctest: see docs/reliability.md, Rerun).
INSTANTIATE_TEST_SUITE_P(DISABLED_Trio, E2eTeamKill,
                         ::testing::Values(std::make_pair(42, Victim::kWatcher)), KillName);

}  // namespace
}  // namespace overwatch::nodes::testing
