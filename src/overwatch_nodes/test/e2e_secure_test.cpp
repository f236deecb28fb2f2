// DDS end to end with DDS-Security (docs/security.md), on a keystore made by
// deploy/keystore.sh for the lab team (r4, r5):
//  - the whole lab mission through launch_sim.sh --secure succeeds, on Fast DDS and on Cyclone,
//    while a participant without certificates, there from the start, gets none of r4's
//    messages or images;
//  - a participant without certificates cannot drive r4: its commands leave the base at rest
//    (the world's ground truth), where the same commands from r4's behavior enclave move it;
//  - mixed vendors succeed with r4 on Cyclone and r5 on Fast DDS (who starts each handshake).
// Domains 218 (Fast DDS) and 219 (Cyclone); e2e tests run side by side, each on its own domain.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "e2e_common.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/security.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/report/truth_log.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;
namespace topics = dds::topics;

struct Case {
  int domain;
  std::string vendor;  // fastdds | cyclonedds
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.vendor << " on domain " << c.domain; }

dds::Vendor VendorOf(const Case& c) {
  return c.vendor == "fastdds" ? dds::Vendor::kFastDds : dds::Vendor::kCycloneDds;
}

// deploy/keystore.sh create <dir>/keystore (team r4, r5); its path.
std::string MakeKeystore(const TempDir& dir) {
  const std::string keystore = dir / "keystore";
  const std::string command = "'" + SourceRoot() + "/deploy/keystore.sh' create '" + keystore +
                              "' --team r4,r5 --days 2 > '" + (dir / "keystore.log") + "' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return keystore;
}

// The environment of a process running as `enclave` of keystore.
std::map<std::string, std::string> SecureEnv(const Case& c, const std::string& keystore,
                                             const std::string& enclave) {
  auto env = VendorEnv(c.vendor);
  env[dds::kSecurityEnableEnvVar] = "true";
  env[dds::kSecurityStrategyEnvVar] = "Enforce";
  env[dds::kSecurityKeystoreEnvVar] = keystore;
  env[dds::kSecurityEnclaveEnvVar] = enclave;
  return env;
}

dds::Participant SecureParticipant(const Case& c, const std::string& keystore,
                                   const std::string& enclave) {
  dds::ParticipantOptions o;
  o.vendor = VendorOf(c);
  o.domain_id = c.domain;
  o.name = "e2e_secure" + enclave;
  o.security = dds::SecurityOptions::ForEnclave(keystore, enclave);
  return dds::Participant(o);
}

class E2eSecure : public ::testing::TestWithParam<Case> {};

// launch_sim --secure with these vendors ("r4=...,r5=..."); c.vendor is the outsider's, r4's.
void ExpectSecureMission(const Case& c, const std::string& vendors) {
  TempDir dir;
  ShmJanitor janitor;
  const std::string keystore = MakeKeystore(dir);
  const dds::Participant outsider = TestParticipant(c.domain, VendorOf(c));
  dds::Reader<msgs::RobotMessage> messages(outsider, topics::Message("r4"),
                                           dds::QosProfile::Messages());
  dds::Reader<msgs::Image> images(outsider, topics::CameraImage("r4", topics::CameraSide::kLeft),
                                  dds::QosProfile::Images());
  const char* path = std::getenv("PATH");
  Child launch({"/bin/bash", SourceRoot() + "/deploy/launch_sim.sh", "--arena", Lab(), "--seed",
                "1", "--vendor", vendors, "--domain",
                std::to_string(c.domain), "--out-dir", dir / "out", "--rtf", Rtf(), "--secure",
                keystore},
               {{"PATH", std::string(OVERWATCH_NODES_BIN_DIR) + ":" + (path ? path : "/bin")}},
               dir / "launch_sim.log", /*own_group=*/true);
  std::size_t stolen = 0;
  WaitUntil([&] {
    stolen += messages.Take().size() + images.Take().size();
    return launch.Poll().has_value();
  }, milliseconds(1500 * 1000), milliseconds(200));
  ASSERT_TRUE(launch.Poll().has_value()) << "mission still running:\n" << launch.Log();
  EXPECT_EQ(*launch.Poll(), 0) << launch.Log();
  std::ifstream in(dir / "out/report.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_TRUE(r.at("success").get<bool>()) << r.at("failures").dump();
  for (const char* robot : {"r4", "r5"}) {
    EXPECT_TRUE(r.at("robots").at(robot).at("reached_endpoint").get<bool>()) << robot;
  }
  // The robots talked and saw (the mission needs both), the outsider got none of it.
  EXPECT_GT(r.at("messages").at("received").get<int>(), 0);
  EXPECT_EQ(stolen, 0u);
  EXPECT_NE(launch.Log().find("DDS-Security on"), std::string::npos) << launch.Log();
  std::printf("[ figures  ] secure lab mission on %s: sim %.1f s, wall %.1f s\n",
              vendors.c_str(), r.at("sim_time_s").get<double>(), r.at("wall_time_s").get<double>());
}

TEST_P(E2eSecure, LabMissionSucceedsAndAnOutsiderReadsNothing) {
  const Case& c = GetParam();
  ExpectSecureMission(c, "r4=" + c.vendor + ",r5=" + c.vendor);
}

// Mixed vendors work when, in every pair of nodes that must talk, the Cyclone side starts the
// handshake (docs/security.md, "Mixed vendors"): with r4 (and so the world and the map server)
// on Cyclone and r5 on Fast DDS, that holds for the lab team's enclave names.
TEST(E2eSecureMixed, LabMissionSucceedsWithCycloneStartingEveryNeededHandshake) {
  ExpectSecureMission(Case{219, "cyclonedds"}, "r4=cyclonedds,r5=fastdds");
}

// Sends `speed` on rt/r4/cmd_vel every 50 ms for `duration`.
void Drive(dds::Writer<msgs::Twist>& cmd, double speed, milliseconds duration) {
  WaitUntil([&] {
    cmd.Write(dds::ToMsg(Twist2D{speed, 0.0}));
    return false;
  }, duration, milliseconds(50));
}

TEST_P(E2eSecure, AnOutsidersCommandsLeaveTheBaseAtRest) {
  TempDir dir;
  ShmJanitor janitor;
  const Case& c = GetParam();
  const std::string keystore = MakeKeystore(dir);
  const std::string d = std::to_string(c.domain);
  Child world({Bin("overwatch_world"), "--arena", Lab(), "--domain", d, "--socket-dir",
               dir.path(), "--truth-log", dir / "truth.csv"},
              SecureEnv(c, keystore, "/world"), dir / "world.log");
  std::map<std::string, std::unique_ptr<Child>> bridges;
  for (const std::string robot : {"r4", "r5"}) {
    ASSERT_TRUE(WaitUntil([&] { return std::filesystem::exists(dir / (robot + ".sock")); },
                          milliseconds(20000))) << world.Log();
    bridges[robot] = std::make_unique<Child>(
        std::vector<std::string>{Bin("overwatch_bridge"), "--robot", robot, "--world-socket",
                                 dir / (robot + ".sock"), "--domain", d},
        SecureEnv(c, keystore, "/" + robot + "/bridge"), dir / (robot + "_bridge.log"));
  }
  // r4's behavior enclave watches r4's odometry (the rig works, the base is at rest) and, last,
  // drives it (the control). One secure identity in this process: Cyclone gives a process's
  // domain the permissions of its first participant.
  const dds::Participant behavior = SecureParticipant(c, keystore, "/r4/behavior");
  dds::Reader<msgs::Odometry> odom(behavior, topics::Odometry("r4"), dds::QosProfile::SensorData());
  ASSERT_TRUE(odom.WaitForWriters(1, std::chrono::seconds(30))) << bridges["r4"]->Log();

  // The outsider: plain. Beside a secure Cyclone participant a plain Cyclone one cannot be made
  // in the same process, so next to Cyclone it is a plain Fast DDS participant.
  const dds::Participant outsider = TestParticipant(c.domain, dds::Vendor::kFastDds);
  dds::Writer<msgs::Twist> intruder(outsider, topics::CmdVel("r4"), dds::QosProfile::Commands());
  Drive(intruder, 0.4, milliseconds(5000));
  double outsider_speed = 0;
  for (const auto& o : odom.Take()) {
    outsider_speed = std::max(outsider_speed, std::abs(dds::ToCore(o).velocity.linear_mps));
  }
  const auto intruder_matched = intruder.events().counts().matched;

  // Control: the same commands from r4's behavior enclave move it. It drives until the odometry
  // shows kControlDistance travelled, not for a fixed time, so a loaded machine only takes longer.
  constexpr double kControlDistance = 0.15;  // m; the truth check below asks for a third of it
  dds::Writer<msgs::Twist> cmd(behavior, topics::CmdVel("r4"), dds::QosProfile::Commands());
  double speed = 0, travelled = 0;
  std::optional<Eigen::Vector2d> origin;
  EXPECT_TRUE(WaitUntil([&] {
    cmd.Write(dds::ToMsg(Twist2D{0.4, 0.0}));
    for (const auto& o : odom.Take()) {
      const Odometry2D odometry = dds::ToCore(o);
      speed = std::max(speed, std::abs(odometry.velocity.linear_mps));
      if (!origin) origin = odometry.pose.position();
      travelled = (odometry.pose.position() - *origin).norm();
    }
    return travelled >= kControlDistance;
  }, milliseconds(60000), milliseconds(50))) << "odometry travelled " << travelled << " m\n"
                                              << bridges["r4"]->Log();

  for (auto& [robot, bridge] : bridges) bridge->Stop();
  world.Stop();  // flushes truth.csv
  // Ground truth: r4 did not move until the behavior enclave drove it.
  const std::vector<report::TruthRow> truth = report::ReadTruthLog(dir / "truth.csv");
  double max_distance_at_rest = -1, max_distance = 0;
  bool moving_seen = false;
  for (const auto& row : truth) {
    if (row.robot != "r4") continue;
    max_distance = std::max(max_distance, row.truth.distance_m);
    if (!moving_seen && std::abs(row.truth.velocity.linear_mps) > 1e-3) moving_seen = true;
    if (!moving_seen) max_distance_at_rest = std::max(max_distance_at_rest, row.truth.distance_m);
  }
  EXPECT_EQ(intruder_matched, 0) << "the outsider's writer matched r4's bridge";
  EXPECT_LT(outsider_speed, 1e-3);
  EXPECT_TRUE(moving_seen) << "the control drive never moved r4";
  EXPECT_LT(max_distance_at_rest, 1e-6);
  EXPECT_GT(max_distance, 0.05);
  std::printf("[ figures  ] %s: outsider 5 s of 0.4 m/s commands -> r4 odometry %.3f m/s; "
              "behavior enclave -> up to %.2f m/s, %.2f m travelled\n",
              c.vendor.c_str(), outsider_speed, speed, max_distance);
}

INSTANTIATE_TEST_SUITE_P(Vendors, E2eSecure,
                         ::testing::Values(Case{218, "fastdds"}, Case{219, "cyclonedds"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.vendor == "fastdds" ? std::string("FastDds")
                                                                 : std::string("Cyclone");
                         });

}  // namespace
}  // namespace overwatch::nodes::testing
