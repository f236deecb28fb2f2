// DDS end to end, the launcher: Ctrl-C on deploy/launch_sim.sh (SIGINT to its whole process
// group, as a terminal sends it) stops every process of the run, each through its own clean
// exit path, leaves no shared memory behind, and exits 130.
#include <csignal>

#include "e2e_common.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

bool Contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(E2eLaunch, CtrlCStopsEveryProcessCleanlyAndExits130) {
  TempDir dir;
  ShmJanitor janitor;
  constexpr int kDomain = 227;
  auto launch = LaunchSim(dir, kDomain, "r4=fastdds,r5=cyclonedds");
  // Mid-mission: the progress line shows a robot bounding.
  ASSERT_TRUE(WaitUntil([&] { return Contains(launch->Log(), "BOUND_FORWARD") || launch->Poll(); },
                        milliseconds(120000)))
      << launch->Log();
  ASSERT_FALSE(launch->Poll().has_value()) << launch->Log();
  ASSERT_EQ(NodesOnDomain(kDomain).size(), 6u) << "world, map server, 2 bridges, 2 behaviors";

  launch->SignalGroup(SIGINT);
  const std::optional<int> code = launch->WaitExit(milliseconds(30000));
  ASSERT_TRUE(code.has_value()) << launch->Log();
  EXPECT_EQ(*code, 130) << launch->Log();
  EXPECT_TRUE(NodesOnDomain(kDomain).empty());
  const std::string out = dir / "out";
  EXPECT_TRUE(Contains(ReadFile(out + "/world.log"), "[world] [info] stopped at sim"));
  EXPECT_TRUE(Contains(ReadFile(out + "/map_server.log"), "[map_server] [info] stopped"));
  for (const std::string r : {"r4", "r5"}) {
    // Every node logs through overwatch_log: its name and the level in each line.
    EXPECT_TRUE(Contains(ReadFile(out + "/" + r + "_behavior.log"), "[" + r + "/behavior] [info]"))
        << r;
    EXPECT_TRUE(Contains(ReadFile(out + "/" + r + "_behavior.log"), "ended at")) << r;
    EXPECT_TRUE(Contains(ReadFile(out + "/" + r + "_bridge.log"), "[" + r + "/bridge] [info]"))
        << r;
    EXPECT_TRUE(Contains(ReadFile(out + "/" + r + "_bridge.log"), "cpu_s=")) << r;  // exit line
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/map.png"));  // the map server's snapshot on exit
  EXPECT_TRUE(janitor.Leftovers().empty());
}

}  // namespace
}  // namespace overwatch::nodes::testing
