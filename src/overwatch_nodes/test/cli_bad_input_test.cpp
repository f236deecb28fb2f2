// Bad input on the command line, in the environment and in the files the deployment's
// executables and launch scripts read (house rule: one line naming the option / file / key and
// the value, exit code 2; never a crash, a hang or a silent success). Each case runs the real
// executable from this build tree; none of them gets as far as starting a DDS participant (the
// few that could are on domain 228 and must fail before any DDS entity exists).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/sim/arena.hpp"
#include "overwatch/sim/beacon_room.hpp"
#include "process_harness.hpp"
#include "temp_dir.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

// One bad invocation. In argv and env values, @BIN@ is the build tree's executables directory,
// @SRC@ the repository root and @DIR@ the test's temp dir (fixtures: WriteFixtures).
struct BadInput {
  BadInput(std::string n, std::vector<std::string> a, std::vector<std::string> e,
           std::map<std::string, std::string> v = {}, std::vector<std::string> x = {})
      : name(std::move(n)), argv(std::move(a)), expect(std::move(e)), env(std::move(v)),
        absent(std::move(x)) {}
  std::string name;
  std::vector<std::string> argv;
  std::vector<std::string> expect;  // substrings of the one line of output
  std::map<std::string, std::string> env;
  std::vector<std::string> absent;  // files that must not exist afterwards (nothing created)
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string Expand(std::string s, const TempDir& dir) {
  const std::map<std::string, std::string> vars{
      {"@BIN@", OVERWATCH_NODES_BIN_DIR}, {"@SRC@", OVERWATCH_SOURCE_ROOT}, {"@DIR@", dir.path()}};
  for (const auto& [key, value] : vars) {
    for (auto at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
      s.replace(at, key.size(), value);
    }
  }
  return s;
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string Lab() { return std::string(OVERWATCH_SOURCE_ROOT) + "/config/arenas/lab.yaml"; }

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The files the cases name: arenas with one bad key or value, a robot config with a value out
// of range. (The deployment report's cases, on broken logs, are overwatch_report's.)
void WriteFixtures(const TempDir& dir) {
  const std::string lab = ReadAll(Lab());
  std::string bad_key = lab, bad_value = lab;
  bad_key.replace(bad_key.find("wall_height:"), 12, "wal_height:");
  bad_value.replace(bad_value.find("wall_height: 1.0"), 16, "wall_height: tall");
  Write(dir / "bad_key.yaml", bad_key);
  Write(dir / "bad_value.yaml", bad_value);
  // Teams out of the 2-5 rule: the squad with a sixth robot, the lab with one robot left.
  std::string six = ReadAll(std::string(OVERWATCH_SOURCE_ROOT) + "/config/arenas/squad.yaml");
  const std::string robots_key = "robots:\n";
  six.insert(six.find(robots_key) + robots_key.size(), "  r9: [0.8, 0.8, 0]\n");
  Write(dir / "team_of_6.yaml", six);
  std::string one = lab;
  const std::size_t r5 = one.find("\n  r5:");
  one.erase(r5, one.find('\n', r5 + 1) - r5);
  Write(dir / "team_of_1.yaml", one);
  std::string robot = ReadAll(std::string(OVERWATCH_SOURCE_ROOT) + "/config/robots/atrv_jr.yaml");
  auto robot_with = [&robot](const std::string& from, const std::string& to) {
    std::string text = robot;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  Write(dir / "bad_robot.yaml", robot_with("hfov_rad: 1.0472", "hfov_rad: 3"));
  Write(dir / "bad_robot_key.yaml", robot_with("pan_rate_radps:", "pan_rate_dps:"));
  Write(dir / "bad_robot_type.yaml", robot_with("width_px: 320", "width_px: wide"));
  Write(dir / "bad_robot_side.yaml", robot_with("side: rear}", "side: top}"));
  Write(dir / "bad_robot_speed.yaml", robot_with("max_speed_mps: 0.5", "max_speed_mps: -0.5"));
  Write(dir / "bad_qos.yaml", "profiles:\n  messages:\n    depth: 0\n");
}

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

// Runs case c with the fixtures in dir: exit code 2, exactly one line, naming what it expects.
// The environment every node of these tests runs in: the build's executables first on PATH,
// Fast DDS with its built-in defaults (no config file).
std::map<std::string, std::string> NodeEnvironment() {
  const char* path = std::getenv("PATH");
  return {{"PATH", std::string(OVERWATCH_NODES_BIN_DIR) + ":" + (path ? path : "/usr/bin:/bin")},
          {"OVERWATCH_DDS", "fastdds"}, {"OVERWATCH_DDS_CONFIG", ""}};
}

void ExpectOneLineAndExitCode2(const BadInput& c, const TempDir& dir) {
  std::vector<std::string> argv;
  for (const std::string& a : c.argv) argv.push_back(Expand(a, dir));
  std::map<std::string, std::string> env = NodeEnvironment();
  for (const auto& [k, v] : c.env) env[k] = Expand(v, dir);
  Child child(argv, env, dir / "output.log", /*own_group=*/true);
  const std::optional<int> code = child.WaitExit(milliseconds(10000));
  const std::string out = child.Log();
  ASSERT_TRUE(code.has_value()) << "no exit within 10 s; output:\n" << out;
  EXPECT_EQ(*code, 2) << out;
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.find('\n'), out.size() - 1) << "expected exactly one line:\n" << out;
  for (const std::string& e : c.expect) {
    EXPECT_NE(out.find(Expand(e, dir)), std::string::npos) << "'" << e << "' not in: " << out;
  }
  for (const std::string& f : c.absent) {
    EXPECT_FALSE(std::filesystem::exists(Expand(f, dir))) << f << " was created";
  }
}

TEST_P(CliBadInput, OneLineNamingTheInputAndExitCode2) {
  TempDir dir;
  WriteFixtures(dir);
  ExpectOneLineAndExitCode2(GetParam(), dir);
}

// Not bad input but a start that never completes (no bridge ever connects, as when a secure
// handshake is refused): past --start-timeout the world ends by itself, exit 1, naming who is
// missing, instead of holding sim time at 0 forever.
TEST(WorldStart, NoBridgeWithinTheStartTimeoutEndsTheWorldWithExit1NamingTheMissing) {
  TempDir dir;
  const std::vector<std::string> argv{std::string(OVERWATCH_NODES_BIN_DIR) + "/overwatch_world",
                                      "--arena", Lab(), "--domain", "228", "--socket-dir",
                                      dir / "sock", "--wait-readers", "4", "--start-timeout", "1"};
  Child child(argv, NodeEnvironment(), dir / "output.log", /*own_group=*/true);
  const std::optional<int> code = child.WaitExit(milliseconds(15000));
  const std::string out = child.Log();
  ASSERT_TRUE(code.has_value()) << "still waiting after 15 s:\n" << out;
  EXPECT_EQ(*code, 1) << out;
  EXPECT_NE(out.find("not started after 1 s"), std::string::npos) << out;
  EXPECT_NE(out.find("bridges not connected: r4,r5"), std::string::npos) << out;
  EXPECT_NE(out.find("rt/clock has 0 of 4 readers"), std::string::npos) << out;
}

// Not bad input: the briefing launch_sim takes from the world for the behaviors (END slots off a
// corner). It must be what `overwatch mission` measures (default_controller.cpp) for the same
// arena, team size and robot, so that both runs brief their robots alike.
TEST(WorldBriefing, PrintsTheBeaconSideRoomTheInProcessRunnerMeasures) {
  TempDir dir;
  std::string corner = ReadAll(Lab());  // the beacon 1 m from the room's south-east corner
  corner.replace(corner.find("at: [11.95, 4.0]"), 16, "at: [11.95, 1.0]");
  Write(dir / "corner.yaml", corner);
  const std::string root = OVERWATCH_SOURCE_ROOT;
  const ::overwatch::robot::RobotConfig robot =
      ::overwatch::robot::LoadRobotConfig(::overwatch::robot::DefaultRobotConfigPath());
  int run = 0;
  for (const std::string& file :
       {dir / "corner.yaml", Lab(), root + "/config/arenas/squad.yaml"}) {
    const std::vector<std::string> argv{std::string(OVERWATCH_NODES_BIN_DIR) + "/overwatch_world",
                                        "--arena", file, "--print-beacon-side-room"};
    Child child(argv, NodeEnvironment(), dir / ("side_room" + std::to_string(++run) + ".log"),
                /*own_group=*/true);
    const std::optional<int> code = child.WaitExit(milliseconds(15000));
    const std::string out = child.Log();
    ASSERT_TRUE(code.has_value()) << file << ": still running after 15 s";
    ASSERT_EQ(*code, 0) << file << ": " << out;
    const ::overwatch::sim::Arena arena = ::overwatch::sim::LoadTeamArena(file);
    const ::overwatch::sim::BeaconSideRoom want = ::overwatch::sim::MeasureBeaconSideRoom(
        arena, ::overwatch::behavior::EndZoneDepth(
                   ::overwatch::behavior::TeamEndpointRadius(1.5, arena.robots.size()),
                   robot.base.radius_m));
    const std::size_t comma = out.find(',');
    ASSERT_NE(comma, std::string::npos) << file << ": " << out;
    // Shortest round-trip decimals: the exact doubles come back.
    EXPECT_EQ(std::stod(out.substr(0, comma)), want.ccw_m) << file << ": " << out;
    EXPECT_EQ(std::stod(out.substr(comma + 1)), want.cw_m) << file << ": " << out;
    if (file == dir / "corner.yaml") {  // south of the beacon, 1 m of wall; north, 7 m
      EXPECT_LT(want.ccw_m, 1.01) << out;
      EXPECT_GT(want.cw_m, 5.0) << out;
    }
  }
}

// Shorthands for the tables.
const std::string kWorld = "@BIN@/overwatch_world";
const std::string kBridge = "@BIN@/overwatch_bridge";
const std::string kBehavior = "@BIN@/overwatch_behavior";
const std::string kMap = "@BIN@/overwatch_map_server";
const std::map<std::string, std::string> kBogusVendor{{"OVERWATCH_DDS", "bogus"}};
const std::map<std::string, std::string> kNoConfig{{"OVERWATCH_DDS_CONFIG", "@DIR@/none.xml"}};
// OVERWATCH_QOS_FILE (docs/dds.md): read by every node's participant options.
const std::map<std::string, std::string> kBadQos{{"OVERWATCH_QOS_FILE", "@DIR@/bad_qos.yaml"}};
const std::vector<std::string> kBadQosLine{"@DIR@/bad_qos.yaml", "profiles.messages.depth", ": 0:"};

std::vector<BadInput> WorldCases() {
  const std::string lab = Lab();
  const std::vector<std::string> run{kWorld, "--arena", lab, "--domain", "228", "--socket-dir",
                                     "@DIR@/sock", "--truth-log", "@DIR@/t.csv"};
  const std::vector<std::string> nothing{"@DIR@/sock/r4.sock", "@DIR@/t.csv"};
  return {
      {"world_unknown_option", {kWorld, "--arena", lab, "--bogus", "1"}, {"--bogus"}},
      {"world_missing_arena", {kWorld, "--seed", "3"}, {"--arena", "required"}},
      {"world_domain_999", {kWorld, "--arena", lab, "--domain", "999"}, {"--domain", "999"}},
      {"world_domain_minus_1", {kWorld, "--arena", lab, "--domain", "-1"}, {"--domain", "-1"}},
      {"world_rtf_0", {kWorld, "--arena", lab, "--rtf", "0"}, {"rtf", "= 0"}},
      {"world_side_room_radius_0_1",
       {kWorld, "--arena", lab, "--print-beacon-side-room", "--endpoint-radius", "0.1"},
       {"--endpoint-radius", "0.1"}},
      {"world_rtf_minus_1", {kWorld, "--arena", lab, "--rtf", "-1"}, {"rtf", "-1"}},
      {"world_rtf_nan", {kWorld, "--arena", lab, "--rtf", "nan"}, {"rtf", "nan"}},
      {"world_rtf_text", {kWorld, "--arena", lab, "--rtf", "fast"}, {"--rtf", "fast"}},
      {"world_start_timeout_negative", {kWorld, "--arena", lab, "--start-timeout", "-1"},
       {"--start-timeout", "-1"}},
      {"world_arena_missing", {kWorld, "--arena", "@DIR@/none.yaml"}, {"@DIR@/none.yaml"}},
      // A team is 2 to 5 robots (docs/arenas.md); the DDS deployment runs all of them.
      {"world_arena_team_of_6", {kWorld, "--arena", "@DIR@/team_of_6.yaml"},
       {"team_of_6.yaml", "robots", "got 6"}},
      {"world_arena_team_of_1", {kWorld, "--arena", "@DIR@/team_of_1.yaml"},
       {"team_of_1.yaml", "robots", "got 1"}},
      {"world_arena_bad_key", {kWorld, "--arena", "@DIR@/bad_key.yaml"},
       {"@DIR@/bad_key.yaml", "wal_height"}},
      {"world_arena_bad_value", {kWorld, "--arena", "@DIR@/bad_value.yaml"},
       {"@DIR@/bad_value.yaml", "wall_height", "tall"}},
      {"world_robot_config_missing", {kWorld, "--arena", lab, "--robot-config", "@DIR@/none.yaml"},
       {"@DIR@/none.yaml", "cannot open"}},
      {"world_robot_config_bad_value",
       {kWorld, "--arena", lab, "--robot-config", "@DIR@/bad_robot.yaml"},
       {"@DIR@/bad_robot.yaml", "camera.hfov_rad", "got 3"}},
      {"world_robot_config_unknown_key",
       {kWorld, "--arena", lab, "--robot-config", "@DIR@/bad_robot_key.yaml"},
       {"@DIR@/bad_robot_key.yaml", "camera.pan_rate_dps"}},
      {"world_log_level_bogus", {kWorld, "--arena", lab, "--log-level", "loud"},
       {"--log-level", "loud"}},
      {"world_log_level_env_bogus", run, {"OVERWATCH_LOG_LEVEL", "shout"},
       {{"OVERWATCH_LOG_LEVEL", "shout"}}, nothing},
      {"world_dds_bogus", run, {"OVERWATCH_DDS", "bogus"}, kBogusVendor, nothing},
      {"world_dds_config_missing", run, {"@DIR@/none.xml"}, kNoConfig, nothing},
      {"world_qos_file_bad", run, kBadQosLine, kBadQos, nothing},
  };
}

std::vector<BadInput> BridgeCases() {
  const std::vector<std::string> run{kBridge, "--robot", "r4", "--domain", "228",
                                     "--world-socket", "@DIR@/r4.sock"};
  return {
      {"bridge_unknown_option", {kBridge, "--robot", "r4", "--bogus"}, {"--bogus"}},
      {"bridge_missing_robot", {kBridge, "--backend", "sim"}, {"--robot", "required"}},
      {"bridge_domain_999", {kBridge, "--robot", "r4", "--domain", "999"}, {"--domain", "999"}},
      {"bridge_domain_minus_1", {kBridge, "--robot", "r4", "--domain", "-1"}, {"--domain", "-1"}},
      {"bridge_backend_bogus", {kBridge, "--robot", "r4", "--backend", "bogus"},
       {"backend", "bogus"}},
      {"bridge_robot_config_missing",
       {kBridge, "--robot", "r4", "--robot-config", "@DIR@/none.yaml"}, {"@DIR@/none.yaml"}},
      {"bridge_robot_config_bad_value",
       {kBridge, "--robot", "r4", "--robot-config", "@DIR@/bad_robot.yaml"},
       {"@DIR@/bad_robot.yaml", "camera.hfov_rad", "got 3"}},
      {"bridge_robot_config_bad_side",
       {kBridge, "--robot", "r4", "--robot-config", "@DIR@/bad_robot_side.yaml"},
       {"@DIR@/bad_robot_side.yaml", "sonar.mounts[0].side", "top"}},
      {"bridge_robot_config_negative_speed",
       {kBridge, "--robot", "r4", "--robot-config", "@DIR@/bad_robot_speed.yaml"},
       {"@DIR@/bad_robot_speed.yaml", "base.max_speed_mps", "-0.5"}},
      {"bridge_log_level_bogus", {kBridge, "--robot", "r4", "--log-level", "loud"},
       {"--log-level", "loud"}},
      {"bridge_dds_bogus", run, {"OVERWATCH_DDS", "bogus"}, kBogusVendor},
      {"bridge_dds_config_missing", run, {"@DIR@/none.xml"}, kNoConfig},
      {"bridge_qos_file_bad", run, kBadQosLine, kBadQos},
      {"bridge_qos_file_missing", run, {"@DIR@/none_qos.yaml", "cannot be read"},
       {{"OVERWATCH_QOS_FILE", "@DIR@/none_qos.yaml"}}},
  };
}

std::vector<BadInput> BehaviorCases() {
  const std::vector<std::string> run{kBehavior, "--robot", "r4", "--companion", "r5",
                                     "--domain", "228", "--log", "@DIR@/b.jsonl"};
  const std::vector<std::string> r4{kBehavior, "--robot", "r4", "--companion", "r5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> v = r4;
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  };
  return {
      {"behavior_unknown_option", with({"--bogus"}), {"--bogus"}},
      {"behavior_missing_robot", {kBehavior, "--companion", "r5"}, {"--robot", "required"}},
      {"behavior_domain_999", with({"--domain", "999"}), {"--domain", "999"}},
      {"behavior_domain_minus_1", with({"--domain", "-1"}), {"--domain", "-1"}},
      {"behavior_companion_timeout_0", with({"--companion-timeout", "0"}),
       {"--companion-timeout", "0"}},
      {"behavior_companion_silence_1", with({"--companion-silence", "1"}),
       {"--companion-silence", "1"}},
      {"behavior_companion_silence_nan", with({"--companion-silence", "nan"}),
       {"companion_silence_s", "nan"}},
      {"behavior_companion_is_robot", {kBehavior, "--robot", "r4", "--companion", "r4"},
       {"team", "'r4' is the robot itself"}},
      {"behavior_team_missing", {kBehavior, "--robot", "r4"}, {"--team", "required"}},
      {"behavior_share_cover_yes", with({"--share-cover", "yes"}),
       {"--share-cover", "'yes'", "not on or off"}},
      {"behavior_side_room_one_value", with({"--beacon-side-room-m", "2.5"}),
       {"--beacon-side-room-m", "'2.5'", "CCW,CW"}},
      {"behavior_side_room_word", with({"--beacon-side-room-m", "2.5,wide"}),
       {"--beacon-side-room-m", "'2.5,wide'"}},
      {"behavior_side_room_nan", with({"--beacon-side-room-m", "nan,1"}),
       {"--beacon-side-room-m", "'nan,1'"}},
      {"behavior_side_room_negative", with({"--beacon-side-room-m=-1,inf"}),
       {"beacon_side_room.ccw_m", "-1"}},
      {"behavior_team_has_robot", {kBehavior, "--robot", "r4", "--team", "r5,r4"},
       {"team 'r5,r4'", "'r4' is the robot itself"}},
      {"behavior_team_duplicate", {kBehavior, "--robot", "r4", "--team", "r5,r6,r5"},
       {"team 'r5,r6,r5'", "'r5' named twice"}},
      {"behavior_team_bad_name", {kBehavior, "--robot", "r4", "--team", "r5,R6"},
       {"team 'r5,R6'", "'R6'", "not a robot name"}},
      {"behavior_team_empty_item", {kBehavior, "--robot", "r4", "--team", "r5,,r6"},
       {"team 'r5,,r6'", "''", "not a robot name"}},
      {"behavior_team_of_6", {kBehavior, "--robot", "r4", "--team", "r1,r2,r3,r5,r6"},
       {"team 'r1,r2,r3,r5,r6'", "1 to 4", "got 5"}},
      {"behavior_team_and_companion",
       {kBehavior, "--robot", "r4", "--team", "r5", "--companion", "r6"},
       {"--companion", "--team"}},
      {"behavior_robot_config_missing", with({"--robot-config", "@DIR@/none.yaml"}),
       {"@DIR@/none.yaml"}},
      {"behavior_robot_config_bad_value", with({"--robot-config", "@DIR@/bad_robot.yaml"}),
       {"@DIR@/bad_robot.yaml", "camera.hfov_rad", "got 3"}},
      {"behavior_robot_config_bad_type", with({"--robot-config", "@DIR@/bad_robot_type.yaml"}),
       {"@DIR@/bad_robot_type.yaml", "camera.width_px", "wide"}},
      {"behavior_log_level_env_bogus", run, {"OVERWATCH_LOG_LEVEL", "shout"},
       {{"OVERWATCH_LOG_LEVEL", "shout"}}, {"@DIR@/b.jsonl"}},
      {"behavior_dds_bogus", run, {"OVERWATCH_DDS", "bogus"}, kBogusVendor, {"@DIR@/b.jsonl"}},
      {"behavior_dds_config_missing", run, {"@DIR@/none.xml"}, kNoConfig, {"@DIR@/b.jsonl"}},
      {"behavior_qos_file_bad", run, kBadQosLine, kBadQos, {"@DIR@/b.jsonl"}},
  };
}

std::vector<BadInput> MapServerCases() {
  const std::vector<std::string> run{kMap, "--robots", "r4,r5", "--domain", "228"};
  return {
      {"map_unknown_option", {kMap, "--robots", "r4", "--bogus"}, {"--bogus"}},
      {"map_missing_robots", {kMap, "--domain", "228"}, {"--robots", "required"}},
      {"map_domain_999", {kMap, "--robots", "r4", "--domain", "999"}, {"--domain", "999"}},
      {"map_domain_minus_1", {kMap, "--robots", "r4", "--domain", "-1"}, {"--domain", "-1"}},
      {"map_six_robots", {kMap, "--robots", "r1,r2,r3,r4,r5,r6"}, {"robots", "6", "5"}},
      {"map_extent_reversed", {kMap, "--robots", "r4", "--extent", "5,5,1,1"},
       {"--extent", "5,5,1,1"}},
      {"map_extent_three", {kMap, "--robots", "r4", "--extent", "1,2,3"}, {"--extent", "1,2,3"}},
      {"map_extent_text", {kMap, "--robots", "r4", "--extent", "a,b,c,d"}, {"--extent", "a"}},
      {"map_png_missing_dir", {kMap, "--robots", "r4", "--png", "@DIR@/nodir/map.png"},
       {"--png", "@DIR@/nodir"}},
      {"map_robot_config_bad_value",
       {kMap, "--robots", "r4", "--robot-config", "@DIR@/bad_robot.yaml"},
       {"@DIR@/bad_robot.yaml", "camera.hfov_rad"}},
      {"map_robot_config_unknown_key",
       {kMap, "--robots", "r4", "--robot-config", "@DIR@/bad_robot_key.yaml"},
       {"@DIR@/bad_robot_key.yaml", "camera.pan_rate_dps"}},
      {"map_log_level_bogus", {kMap, "--robots", "r4", "--log-level", "loud"},
       {"--log-level", "loud"}},
      {"map_dds_bogus", run, {"OVERWATCH_DDS", "bogus"}, kBogusVendor},
      {"map_dds_config_missing", run, {"@DIR@/none.xml"}, kNoConfig},
      {"map_qos_file_bad", run, kBadQosLine, kBadQos},
  };
}

// The launch scripts: every check before anything starts (the out dir is the temp dir's).
std::vector<std::string> LaunchSim(std::vector<std::string> extra) {
  std::vector<std::string> v{"/bin/bash", "@SRC@/deploy/launch_sim.sh", "--domain", "228",
                             "--out-dir", "@DIR@/out"};
  v.insert(v.end(), extra.begin(), extra.end());
  return v;
}
const std::string kLaunchRobot = "@SRC@/deploy/launch_robot.sh";

std::vector<BadInput> LaunchCases() {
  return {
      {"launch_sim_unknown_option", LaunchSim({"--bogus"}), {"--bogus"}},
      {"launch_sim_share_cover_1", LaunchSim({"--share-cover", "1"}), {"--share-cover", "'1'"}},
      {"launch_sim_vendor_bogus", LaunchSim({"--vendor", "r4=bogus"}), {"bogus"}},
      {"launch_sim_vendor_robot_not_in_arena", LaunchSim({"--vendor", "r9=fastdds"}),
       {"--vendor", "r9"}},
      {"launch_sim_arena_team_of_6", LaunchSim({"--arena", "@DIR@/team_of_6.yaml"}),
       {"team_of_6.yaml", "robots", "got 6"}},
      {"launch_sim_arena_missing", LaunchSim({"--arena", "@DIR@/none.yaml"}),
       {"--arena", "@DIR@/none.yaml"}},
      {"launch_sim_robot_config_missing", LaunchSim({"--robot-config", "@DIR@/none.yaml"}),
       {"--robot-config", "@DIR@/none.yaml"}},
      {"launch_sim_robot_config_bad_value", LaunchSim({"--robot-config", "@DIR@/bad_robot.yaml"}),
       {"@DIR@/bad_robot.yaml", "camera.hfov_rad"}},
      {"launch_sim_robot_config_bad_type",
       LaunchSim({"--robot-config", "@DIR@/bad_robot_type.yaml"}),
       {"@DIR@/bad_robot_type.yaml", "camera.width_px", "wide"}},
      {"launch_robot_robot_config_missing",
       {"/bin/bash", kLaunchRobot, "r4", "--team", "r5", "--robot-config", "@DIR@/none.yaml",
        "--domain", "228", "--out-dir", "@DIR@/out"},
       {"--robot-config", "@DIR@/none.yaml"}},
      {"launch_robot_vendor_bogus",
       {"/bin/bash", kLaunchRobot, "r4", "--team", "r5", "--vendor", "bogus", "--domain", "228",
        "--out-dir", "@DIR@/out"},
       {"bogus"}},
  };
}

// The launch scripts' argument checks: values checked at parse time, options without a value.
std::vector<BadInput> LaunchArgCases() {
  return {
      {"launch_sim_seed_text", LaunchSim({"--seed", "abc"}), {"--seed", "abc"}},
      {"launch_sim_rtf_text", LaunchSim({"--rtf", "abc"}), {"--rtf", "abc"}},
      {"launch_sim_option_without_value", LaunchSim({"--seed"}), {"--seed"}},
      {"launch_robot_no_robot", {"/bin/bash", kLaunchRobot}, {"ROBOT"}},
      {"launch_robot_option_without_value", {"/bin/bash", kLaunchRobot, "r4", "--vendor"},
       {"--vendor"}},
      {"launch_robot_share_cover_on_off",
       {"/bin/bash", kLaunchRobot, "r4", "--team", "r5", "--share-cover", "on,off"},
       {"--share-cover", "'on,off'"}},
      {"launch_robot_bad_robot_name", {"/bin/bash", kLaunchRobot, "R4", "--team", "r5"},
       {"robot name 'R4'", "not a robot name"}},
      {"launch_robot_team_missing", {"/bin/bash", kLaunchRobot, "r4", "--domain", "228"},
       {"--team ''", "1 to 4"}},
      {"launch_robot_team_has_robot", {"/bin/bash", kLaunchRobot, "r4", "--team", "r5,r4"},
       {"--team 'r5,r4'", "'r4' is the robot itself"}},
      {"launch_robot_team_duplicate", {"/bin/bash", kLaunchRobot, "r4", "--team", "r5,r5"},
       {"--team 'r5,r5'", "'r5' named twice"}},
      {"launch_robot_team_bad_name", {"/bin/bash", kLaunchRobot, "r4", "--team", "r5,R6"},
       {"--team 'r5,R6'", "'R6'", "not a robot name"}},
      {"launch_robot_team_of_6",
       {"/bin/bash", kLaunchRobot, "r4", "--team", "r1,r2,r3,r5,r6"},
       {"--team 'r1,r2,r3,r5,r6'", "1 to 4"}},
  };
}

// DDS-Security (docs/security.md). Keystores made by deploy/keystore.sh in the temp dir:
//   @DIR@/ks          team r4, r5; then r4/behavior's signed permissions tampered with (one
//                     topic of the signed text changed) and r4/bridge's re-signed by the
//                     permissions CA with a validity that ended in 2020
//                     and r5/behavior given r4/bridge's permissions (signed, another subject)
//   @DIR@/ks_expired  team r4 only, everything (certificates too) valid on 2020-01-01 only
// Each case makes only the keystores it names.
void Shell(const std::string& command) {
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

void WriteSecurityFixtures(const TempDir& dir, const BadInput& c) {
  std::string names;
  for (const auto& a : c.argv) names += a + " ";
  for (const auto& [k, v] : c.env) names += v + " ";
  for (const auto& e : c.expect) names += e + " ";
  const std::string keystore = std::string(OVERWATCH_SOURCE_ROOT) + "/deploy/keystore.sh";
  if (names.find("ks_expired") != std::string::npos) {
    Shell(keystore + " create " + (dir / "ks_expired") +
          " --team r4 --valid-from 2020-01-01 --days 1 >/dev/null");
  }
  const bool needs_ks = names.find("@DIR@/ks ") != std::string::npos ||
                        names.find("@DIR@/ks/") != std::string::npos;
  if (!needs_ks) return;
  Shell(keystore + " create " + (dir / "ks") + " --team r4,r5 >/dev/null");
  Shell("cp " + (dir / "ks/enclaves/r4/bridge/permissions.p7s") + " " +
        (dir / "ks/enclaves/r5/behavior/permissions.p7s"));
  const std::string tampered = dir / "ks/enclaves/r4/behavior/permissions.p7s";
  std::string text = ReadAll(tampered);
  text.replace(text.find("rt/r4/cmd_vel"), 13, "rt/r5/cmd_vel");
  Write(tampered, text);
  const std::string bridge = dir / "ks/enclaves/r4/bridge";
  Shell("sed -i -e 's#<not_before>.*<#<not_before>2020-01-01T00:00:00<#' -e "
        "'s#<not_after>.*<#<not_after>2020-01-02T00:00:00<#' " + bridge + "/permissions.xml");
  Shell("openssl smime -sign -text -in " + bridge + "/permissions.xml -out " + bridge +
        "/permissions.p7s -signer " + (dir / "ks/public/permissions_ca.cert.pem") + " -inkey " +
        (dir / "ks/private/permissions_ca.key.pem"));
}

class CliBadSecurity : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadSecurity, OneLineNamingTheFileAndExitCode2) {
  TempDir dir;
  WriteFixtures(dir);
  WriteSecurityFixtures(dir, GetParam());
  ExpectOneLineAndExitCode2(GetParam(), dir);
}

std::map<std::string, std::string> Secure(const std::string& vendor, const std::string& keystore,
                                          const std::string& enclave) {
  return {{"OVERWATCH_DDS", vendor}, {"ROS_SECURITY_ENABLE", "true"},
          {"ROS_SECURITY_STRATEGY", "Enforce"}, {"ROS_SECURITY_KEYSTORE", "@DIR@/" + keystore},
          {"ROS_SECURITY_ENCLAVE", enclave}};
}

std::vector<BadInput> SecurityCases() {
  const std::vector<std::string> behavior{kBehavior, "--robot", "r4", "--companion", "r5",
                                          "--domain", "228", "--log", "@DIR@/b.jsonl"};
  const std::vector<std::string> bridge{kBridge, "--robot", "r4", "--world-socket",
                                        "@DIR@/none.sock", "--domain", "228"};
  const std::vector<std::string> world{kWorld, "--arena", Lab(), "--domain", "228",
                                       "--socket-dir", "@DIR@/sock"};
  const std::string tampered = "@DIR@/ks/enclaves/r4/behavior/permissions.p7s";
  const std::string expired = "@DIR@/ks/enclaves/r4/bridge/permissions.p7s";
  std::vector<BadInput> cases;
  for (const std::string vendor : {"fastdds", "cyclonedds"}) {
    cases.push_back({"behavior_tampered_permissions_" + vendor, behavior,
                     {tampered, "signature does not verify"},
                     Secure(vendor, "ks", "/r4/behavior"), {"@DIR@/b.jsonl"}});
    cases.push_back({"bridge_expired_permissions_" + vendor, bridge, {expired, "expired"},
                     Secure(vendor, "ks", "/r4/bridge")});
    cases.push_back({"world_expired_keystore_" + vendor, world,
                     {"@DIR@/ks_expired/enclaves/world/cert.pem", "expired"},
                     Secure(vendor, "ks_expired", "/world"), {"@DIR@/sock/r4.sock"}});
    cases.push_back({"behavior_permissions_of_another_subject_" + vendor,
                     {kBehavior, "--robot", "r5", "--companion", "r4", "--domain", "228"},
                     {"@DIR@/ks/enclaves/r5/behavior", "refused by"},
                     Secure(vendor, "ks", "/r5/behavior")});
  }
  auto no_keystore = Secure("fastdds", "ks", "/r4/behavior");
  no_keystore.erase("ROS_SECURITY_KEYSTORE");
  auto bogus_enable = Secure("fastdds", "ks", "/r4/behavior");
  bogus_enable["ROS_SECURITY_ENABLE"] = "yes";
  bogus_enable["ROS_SECURITY_KEYSTORE"] = "@DIR@/none";  // never read: the variable is wrong first
  const std::vector<BadInput> more{
      {"behavior_enclave_not_in_keystore", behavior,
       {"@DIR@/ks/enclaves/r9/behavior", "no such enclave"},
       Secure("fastdds", "ks", "/r9/behavior")},
      {"behavior_keystore_not_set", behavior, {"ROS_SECURITY_KEYSTORE is not set"}, no_keystore},
      {"behavior_enable_bogus", behavior, {"ROS_SECURITY_ENABLE", "yes"}, bogus_enable},
      {"launch_sim_secure_not_a_keystore", LaunchSim({"--secure", "@DIR@"}),
       {"--secure", "not a keystore"}},
      {"launch_sim_secure_robot_not_in_keystore", LaunchSim({"--secure", "@DIR@/ks_expired"}),
       {"@DIR@/ks_expired", "no enclave /r5/bridge"}},
      {"launch_robot_secure_not_a_keystore",
       {"/bin/bash", kLaunchRobot, "r4", "--team", "r5", "--secure", "@DIR@/none", "--domain",
        "228", "--out-dir", "@DIR@/out"},
       {"--secure", "@DIR@/none"}},
  };
  cases.insert(cases.end(), more.begin(), more.end());
  return cases;
}

// The network lab's options (docs/network.md): checked before anything starts, root or not.
std::vector<BadInput> NetnsCases() {
  return {
      {"launch_sim_link_without_netns", LaunchSim({"--link-delay-ms", "5"}),
       {"--link-delay-ms", "needs --netns"}},
      {"launch_sim_link_loss_above_1", LaunchSim({"--netns", "--link-loss", "1.5"}),
       {"--link-loss", "1.5"}},
      {"launch_sim_link_delay_text", LaunchSim({"--netns", "--link-delay-ms", "abc"}),
       {"--link-delay-ms", "'abc'"}},
      {"launch_sim_link_delay_negative", LaunchSim({"--netns", "--link-delay-ms", "-5"}),
       {"--link-delay-ms", "-5"}},
      {"launch_sim_link_rate_negative", LaunchSim({"--netns", "--link-rate-kbit", "-3"}),
       {"--link-rate-kbit", "-3"}},
      {"launch_sim_link_jitter_above_delay",
       LaunchSim({"--netns", "--link-delay-ms", "5", "--link-jitter-ms", "10"}),
       {"--link-jitter-ms", "10", "5"}},
      {"launch_sim_link_robot_not_in_arena", LaunchSim({"--netns", "--link", "r9:delay_ms=5"}),
       {"--link 'r9:delay_ms=5'", "r9"}},
      {"launch_sim_link_unknown_key", LaunchSim({"--netns", "--link", "r5:dealy_ms=5"}),
       {"--link", "dealy_ms"}},
      {"launch_sim_link_no_values", LaunchSim({"--netns", "--link", "r5"}),
       {"--link 'r5'", "KEY=VALUE"}},
      {"launch_sim_link_bad_direction", LaunchSim({"--netns", "--link", "r5.left:loss=0.1"}),
       {"--link", "left"}},
      {"launch_sim_link_bad_order", LaunchSim({"--netns", "--link", "r5:order=shuffle"}),
       {"--link", "shuffle"}},
      {"launch_sim_link_option_without_value", LaunchSim({"--netns", "--link-delay-ms"}),
       {"--link-delay-ms"}},
      {"launch_robot_netns_no_such_lab",
       {"/bin/bash", kLaunchRobot, "r4", "--team", "r5", "--netns", "nolab", "--domain", "228",
        "--out-dir", "@DIR@/out"},
       {"--netns"}},
  };
}

INSTANTIATE_TEST_SUITE_P(World, CliBadInput, ::testing::ValuesIn(WorldCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Bridge, CliBadInput, ::testing::ValuesIn(BridgeCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Behavior, CliBadInput, ::testing::ValuesIn(BehaviorCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(MapServer, CliBadInput, ::testing::ValuesIn(MapServerCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Launch, CliBadInput, ::testing::ValuesIn(LaunchCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Security, CliBadSecurity, ::testing::ValuesIn(SecurityCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Netns, CliBadInput, ::testing::ValuesIn(NetnsCases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(LaunchArgs, CliBadInput,
                         ::testing::ValuesIn(LaunchArgCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace overwatch::nodes::testing
