// DDS end to end, bridge safety: a killed bridge stops its robot (the world zeroes the command
// when the bridge's socket closes), and a bridge whose commands stop arriving stops the base.
#include <cmath>
#include <cstdio>
#include <regex>

#include "e2e_common.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/world/world_client.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;
namespace topics = dds::topics;

// Drives r4 forward through DDS until its odometry says it moves at >= 0.3 m/s.
class Driver {
 public:
  explicit Driver(const dds::Participant& p)
      : cmd_(p, topics::CmdVel("r4"), dds::QosProfile::Commands()),
        odom_(p, topics::Odometry("r4"), dds::QosProfile::SensorData()),
        clock_(p, std::string(topics::kClock), dds::QosProfile::Clock()) {}

  bool DriveUntilMoving(milliseconds deadline) {
    return WaitUntil([&] {
      cmd_.Write(dds::ToMsg(Twist2D{0.4, 0.0}));
      return Speed() >= 0.3;
    }, deadline, milliseconds(50));
  }
  // Newest odometry forward speed (keeps the last one seen).
  double Speed() {
    for (const auto& o : odom_.Take()) speed_ = dds::ToCore(o).velocity.linear_mps;
    return speed_;
  }
  double SimTime() {
    for (const auto& c : clock_.Take()) sim_s_ = static_cast<double>(dds::ToNanoseconds(c.clock)) * 1e-9;
    return sim_s_;
  }

 private:
  dds::Writer<msgs::Twist> cmd_;
  dds::Reader<msgs::Odometry> odom_;
  dds::Reader<msgs::Clock> clock_;
  double speed_ = 0;
  double sim_s_ = 0;
};

TEST(E2eBridge, KilledBridgeStopsItsRobotWithinOneSecond) {
  TempDir dir;
  ShmJanitor janitor;
  constexpr int kDomain = 224;
  WorldRig rig(dir, kDomain, {{"r4", "fastdds"}, {"r5", "cyclonedds"}});
  const dds::Participant p = TestParticipant(kDomain);
  Driver driver(p);
  ASSERT_TRUE(driver.DriveUntilMoving(milliseconds(30000))) << rig.bridge("r4").Log();
  const double sim_at_kill = driver.SimTime();
  rig.bridge("r4").Signal(SIGKILL);
  ASSERT_TRUE(rig.bridge("r4").WaitExit(milliseconds(5000)));

  // The dead bridge's socket is free again once the world has noticed; read the truth there.
  std::unique_ptr<world::WorldClient> truth;
  ASSERT_TRUE(WaitUntil([&] {
    try {
      truth = std::make_unique<world::WorldClient>(rig.socket("r4"));
      return true;
    } catch (const robot::RobotError&) {
      return false;
    }
  }, milliseconds(5000)));
  std::optional<double> stopped_at;
  ASSERT_TRUE(WaitUntil([&] {
    const robot::Stamped<world::Truth> t = truth->GetTruth();
    if (std::abs(t.value.velocity.linear_mps) > 1e-3) return false;
    stopped_at = static_cast<double>(t.stamp_ns) * 1e-9;
    return true;
  }, milliseconds(5000), milliseconds(5)));
  EXPECT_LE(*stopped_at - sim_at_kill, 1.0) << "killed at sim " << sim_at_kill;
  std::printf("[ figures  ] killed at sim %.2f s, at rest at sim %.2f s: %.2f s\n", sim_at_kill,
              *stopped_at, *stopped_at - sim_at_kill);
  // The world drops the bridge on EOF ("bridge closed its connection") or, when the kill cut a
  // frame short, on the socket error (e.g. a reset); either way it names r4 and stops it.
  const std::regex dropped(R"(r4: [^\n]*; robot stopped)");
  EXPECT_TRUE(WaitUntil([&] { return std::regex_search(rig.world().Log(), dropped); },
                        milliseconds(5000)))
      << rig.world().Log();
}

TEST(E2eBridge, CommandsThatStopArrivingStopTheBase) {
  TempDir dir;
  ShmJanitor janitor;
  constexpr int kDomain = 225;
  WorldRig rig(dir, kDomain, {{"r4", "cyclonedds"}, {"r5", "fastdds"}});
  const dds::Participant p = TestParticipant(kDomain);
  Driver driver(p);
  ASSERT_TRUE(driver.DriveUntilMoving(milliseconds(30000))) << rig.bridge("r4").Log();
  const auto silent_from = Clock::now();
  // No more commands: within the 0.5 s deadline plus braking the base must be at rest.
  ASSERT_TRUE(WaitUntil([&] { return std::abs(driver.Speed()) < 0.02; }, milliseconds(5000)));
  const double waited_s = std::chrono::duration<double>(Clock::now() - silent_from).count();
  std::printf("[ figures  ] commands stopped; odometry at rest %.2f s later\n", waited_s);
  EXPECT_GE(waited_s, 0.45);  // not before the deadline
  EXPECT_LE(waited_s, 2.0);
  EXPECT_NE(rig.bridge("r4").Log().find("no drive command for 0.5 s: base stopped"),
            std::string::npos)
      << rig.bridge("r4").Log();
}

}  // namespace
}  // namespace overwatch::nodes::testing
