// DDS end to end: the companion's behavior is killed mid-mission; the survivor notices through
// DDS liveliness of the companion's message line, stops its robot and ends (exit code 3,
// COMPANION_LOST) instead of waiting forever; the dead behavior's robot is stopped by its
// bridge's command deadline.
#include <cmath>
#include <cstdio>

#include "e2e_common.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/nodes/report/behavior_log.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;
namespace topics = dds::topics;

std::unique_ptr<Child> Behavior(const TempDir& dir, int domain, const std::string& robot,
                                const std::string& companion, const std::string& vendor) {
  return std::make_unique<Child>(
      std::vector<std::string>{Bin("overwatch_behavior"), "--robot", robot, "--companion",
                               companion, "--domain", std::to_string(domain), "--log",
                               dir / (robot + "_behavior.jsonl")},
      VendorEnv(vendor), dir / (robot + "_behavior.log"));
}

double Speed(dds::Reader<msgs::Odometry>& odom, double& last) {
  for (const auto& o : odom.Take()) last = dds::ToCore(o).velocity.linear_mps;
  return last;
}

TEST(E2eCompanion, SurvivorDetectsTheLossThroughLivelinessAndStops) {
  TempDir dir;
  ShmJanitor janitor;
  constexpr int kDomain = 226;
  WorldRig rig(dir, kDomain, {{"r4", "fastdds"}, {"r5", "cyclonedds"}});
  auto r4 = Behavior(dir, kDomain, "r4", "r5", "fastdds");
  auto r5 = Behavior(dir, kDomain, "r5", "r4", "cyclonedds");
  const dds::Participant p = TestParticipant(kDomain);
  dds::Reader<msgs::RobotMessage> line4(p, topics::Message("r4"), dds::QosProfile::Messages());
  dds::Reader<msgs::RobotMessage> line5(p, topics::Message("r5"), dds::QosProfile::Messages());
  dds::Reader<msgs::Odometry> odom4(p, topics::Odometry("r4"), dds::QosProfile::SensorData());
  dds::Reader<msgs::Odometry> odom5(p, topics::Odometry("r5"), dds::QosProfile::SensorData());

  // Mid-mission: both behaviors have talked, and one of them announced a bound.
  bool heard4 = false, heard5 = false, moving = false;
  ASSERT_TRUE(WaitUntil([&] {
    for (const auto& m : line4.Take()) {
      heard4 = true;
      moving |= m.text.rfind("MOVING", 0) == 0;
    }
    for (const auto& m : line5.Take()) {
      heard5 = true;
      moving |= m.text.rfind("MOVING", 0) == 0;
    }
    return heard4 && heard5 && moving;
  }, milliseconds(120000))) << r4->Log() << r5->Log();
  ASSERT_FALSE(r4->Poll()) << r4->Log();

  r5->Signal(SIGKILL);
  const auto killed = Clock::now();
  const std::optional<int> code = r4->WaitExit(milliseconds(15000));
  ASSERT_TRUE(code.has_value()) << "survivor still waiting:\n" << r4->Log();
  EXPECT_EQ(*code, 3) << r4->Log();
  const double detect_s = std::chrono::duration<double>(Clock::now() - killed).count();
  EXPECT_LT(detect_s, 5.0);  // lease 1 s, plus discovery and scheduling slack
  std::printf("[ figures  ] companion killed; survivor ended %.2f s later\n", detect_s);
  const report::BehaviorLog log = report::ReadBehaviorLog(dir / "r4_behavior.jsonl");
  ASSERT_TRUE(log.end.has_value());
  EXPECT_EQ(*log.end, report::EndReason::kCompanionLost);

  // Both robots come to rest: r4 by its behavior's last command, r5 by its bridge's deadline.
  double v4 = 1, v5 = 1;
  EXPECT_TRUE(WaitUntil([&] {
    return std::abs(Speed(odom4, v4)) < 0.02 && std::abs(Speed(odom5, v5)) < 0.02;
  }, milliseconds(5000))) << "v4 " << v4 << " v5 " << v5;
}

}  // namespace
}  // namespace overwatch::nodes::testing
