// The world server and loop over the real simulator, with real sockets; no DDS.
#include "overwatch/nodes/world/world_server.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <thread>

#include "overwatch/nodes/backend/world_robot.hpp"
#include "overwatch/nodes/report/truth_log.hpp"
#include "overwatch/nodes/world/world_client.hpp"
#include "overwatch/nodes/world/world_dispatch.hpp"
#include "overwatch/nodes/world/world_loop.hpp"
#include "temp_dir.hpp"

namespace overwatch::nodes::world {
namespace {

using std::chrono::milliseconds;

const robot::RobotConfig& AtrvJr() {
  static const robot::RobotConfig config = robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  return config;
}

sim::Arena TwoRobotRoom() {
  return sim::ParseArenaText(R"(
name: box
size: [6.0, 4.0]
endpoint: {at: [5.95, 2.0], facing_deg: 180, width: 0.6, squares: 4}
cover: [[[3.0, 1.0], [3.0, 1.8]]]
robots:
  r4: [1.0, 1.5, 0]
  r5: [1.0, 2.8, 0]
)", "box");
}

// Runs the server on its own thread until stopped; the world is only touched there.
class ServedWorld {
 public:
  explicit ServedWorld(const std::string& dir)
      : world_(TwoRobotRoom(), sim::SimOptions{}, AtrvJr(), 3), server_(world_, dir),
        thread_([this] {
          while (!stop_) server_.Serve(milliseconds(5));
        }) {}
  ~ServedWorld() {
    stop_ = true;
    thread_.join();
  }
  // Runs fn on the server thread's world between Serve calls (by stopping the loop briefly).
  template <typename Fn>
  auto WithWorld(Fn fn) {
    stop_ = true;
    thread_.join();
    auto result = fn(world_, server_);
    stop_ = false;
    thread_ = std::thread([this] {
      while (!stop_) server_.Serve(milliseconds(5));
    });
    return result;
  }

 private:
  sim::World world_;
  WorldServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Waits (bounded) until pred(world, server) holds on the server thread.
template <typename Pred>
bool EventuallyOnServer(ServedWorld& served, Pred pred, milliseconds deadline = milliseconds(3000)) {
  const auto until = std::chrono::steady_clock::now() + deadline;
  while (std::chrono::steady_clock::now() < until) {
    if (served.WithWorld(pred)) return true;
    std::this_thread::sleep_for(milliseconds(10));  // re-check interval under the deadline
  }
  return false;
}

TEST(WorldServer, ServesEverySensorOfTheRightRobot) {
  testing::TempDir dir;
  ServedWorld served(dir.path());
  WorldRobot r4("r4", dir / "r4.sock");
  const auto odo = r4.ReadOdometry();
  EXPECT_NEAR(odo.value.pose.x_m, 1.0, 0.05);
  EXPECT_NEAR(odo.value.pose.y_m, 1.5, 0.05);
  EXPECT_NEAR(r4.ReadCompass().value, 0.0, 0.2);
  const auto ring = r4.ReadSonar();
  EXPECT_EQ(ring.value.size(), static_cast<std::size_t>(robot::kNumSonars));
  const robot::CameraFrame frame = r4.GrabFrame(0);
  EXPECT_EQ(frame.rgb.type(), CV_8UC3);
  EXPECT_EQ(frame.rgb.cols, 320);
  EXPECT_EQ(frame.rgb.rows, 240);
  r4.SetPan(1, 0.5);
  EXPECT_TRUE(r4.ReadLadar().has_value());
  WorldRobot r5("r5", dir / "r5.sock");
  EXPECT_NEAR(r5.ReadOdometry().value.pose.y_m, 2.8, 0.05);
}

TEST(WorldServer, CommandsReachTheWorld) {
  testing::TempDir dir;
  ServedWorld served(dir.path());
  WorldRobot r4("r4", dir / "r4.sock");
  r4.SetCommand({0.3, 0.0});
  const double v = served.WithWorld([](sim::World& w, WorldServer&) {
    w.Step(1.0);
    return w.Truth("r4").velocity.linear_mps;
  });
  EXPECT_NEAR(v, 0.3, 0.05);
}

TEST(WorldServer, ABridgeThatGoesAwayStopsItsRobot) {
  testing::TempDir dir;
  ServedWorld served(dir.path());
  {
    WorldRobot r4("r4", dir / "r4.sock");
    r4.SetCommand({0.4, 0.0});
    EXPECT_TRUE(EventuallyOnServer(served, [](sim::World&, WorldServer& s) {
      return s.connected("r4");
    }));
  }  // the bridge's connection closes here, as when its process dies
  ASSERT_TRUE(EventuallyOnServer(served, [](sim::World&, WorldServer& s) {
    return !s.connected("r4");
  }));
  const double v = served.WithWorld([](sim::World& w, WorldServer& s) {
    EXPECT_EQ(s.disconnects(), 1);
    w.Step(1.0);  // enough for the base to decelerate from 0.4 m/s
    return w.Truth("r4").velocity.linear_mps;
  });
  EXPECT_NEAR(v, 0.0, 1e-6);
}

TEST(WorldServer, ASecondBridgeForTheSameRobotIsRefusedWithAReason) {
  testing::TempDir dir;
  ServedWorld served(dir.path());
  WorldRobot first("r4", dir / "r4.sock");
  ASSERT_TRUE(EventuallyOnServer(served, [](sim::World&, WorldServer& s) {
    return s.connected("r4");
  }));
  try {
    WorldRobot second("r4", dir / "r4.sock");
    FAIL() << "second bridge accepted";
  } catch (const robot::RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("already has a bridge"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(first.ReadCompass());  // the first one is unaffected
}

TEST(WorldDispatch, MalformedRequestsGetBadRequestNotACrash) {
  sim::World world(TwoRobotRoom(), sim::SimOptions{}, AtrvJr(), 1);
  sim::SimulatedRobot r4(world, "r4");
  auto status_of = [&](const wire::Bytes& request) {
    const wire::Bytes response = Dispatch(r4, request);
    wire::Decoder d(response);
    return GetResponseHeader(d).status;
  };
  EXPECT_EQ(status_of({}), Status::kBadRequest);
  EXPECT_EQ(status_of({99}), Status::kBadRequest);                         // unknown op
  EXPECT_EQ(status_of({static_cast<std::uint8_t>(Op::kSetCommand), 1}), Status::kBadRequest);
  EXPECT_EQ(status_of({static_cast<std::uint8_t>(Op::kCamera), 7}), Status::kBadRequest);
  EXPECT_EQ(status_of({static_cast<std::uint8_t>(Op::kSonar), 0}), Status::kBadRequest);  // extra
  wire::Encoder nan_cmd;
  nan_cmd.U8(static_cast<std::uint8_t>(Op::kSetCommand));
  Put(nan_cmd, Twist2D{std::nan(""), 0.0});
  EXPECT_EQ(status_of(nan_cmd.Take()), Status::kBadRequest);
  EXPECT_EQ(status_of({static_cast<std::uint8_t>(Op::kTruth)}), Status::kOk);
}

// Found by the world_request fuzz target: HELLO did not check for the end of the request.
TEST(WorldDispatch, AHelloWithTrailingBytesIsABadRequest) {
  sim::World world(TwoRobotRoom(), sim::SimOptions{}, AtrvJr(), 1);
  sim::SimulatedRobot r4(world, "r4");
  wire::Encoder hello;
  hello.U8(static_cast<std::uint8_t>(Op::kHello));
  hello.U32(kProtocolVersion);
  wire::Bytes request = hello.Take();
  const wire::Bytes good = Dispatch(r4, request);
  wire::Decoder ok(good);
  EXPECT_EQ(GetResponseHeader(ok).status, Status::kOk);
  request.push_back(0x11);
  const wire::Bytes bad = Dispatch(r4, request);
  wire::Decoder d(bad);
  EXPECT_EQ(GetResponseHeader(d).status, Status::kBadRequest);
}

TEST(WorldLoop, HoldsTimeUntilReadyThenPacesAndReportsClockAndTruth) {
  testing::TempDir dir;
  sim::World world(TwoRobotRoom(), sim::SimOptions{}, AtrvJr(), 1);
  WorldServer server(world, dir.path());
  WorldLoopOptions options;
  options.pacer.rtf = 20.0;
  options.max_sim_time_s = 2.0;
  int ready_polls = 0;
  std::vector<std::int64_t> clock;
  int truth_rows = 0;
  WorldLoopHooks hooks;
  hooks.ready = [&] { return ++ready_polls >= 3; };
  hooks.clock = [&](std::int64_t t) { clock.push_back(t); };
  hooks.truth = [&](double, const std::string&, const sim::GroundTruth&) { ++truth_rows; };
  WorldLoop loop(world, server, options, hooks);
  const WorldRunSummary s = loop.Run(-1);
  EXPECT_TRUE(s.reached_max_sim_time);
  EXPECT_NEAR(s.sim_time_s, 2.0, 1e-6);
  EXPECT_GE(ready_polls, 3);
  ASSERT_GE(clock.size(), 200u);  // held at 0 at least twice, then every 10 ms of sim time
  EXPECT_EQ(clock.front(), 0);
  EXPECT_TRUE(std::is_sorted(clock.begin(), clock.end()));
  EXPECT_EQ(clock.back(), 2000000000);
  EXPECT_EQ(truth_rows, 2 * 21);  // two robots, at 0 and every 0.1 s for 2 s
  // 2 s of sim at 20x is 0.1 s of wall; allow a slow shared machine 10x that, but not 1x.
  EXPECT_LT(s.wall_time_s, 1.0);
  EXPECT_GT(s.wall_time_s, 0.09);
}

// overwatch_world's clock: every 50 ms of sim time (5 steps), so at the behavior's and the
// sensors' tick times; none in between while the wall gap stays under clock_max_gap_s.
TEST(WorldLoop, PublishesTheClockEveryClockPeriodOfSimTime) {
  testing::TempDir dir;
  sim::World world(TwoRobotRoom(), sim::SimOptions{}, AtrvJr(), 1);
  WorldServer server(world, dir.path());
  WorldLoopOptions options;
  options.pacer.rtf = 20.0;
  options.max_sim_time_s = 1.0;
  options.clock_period_s = 0.05;
  options.clock_max_gap_s = 10.0;  // 1 s of sim at 20x is 50 ms of wall: never reached
  std::vector<std::int64_t> clock;
  WorldLoopHooks hooks;
  hooks.clock = [&](std::int64_t t) { clock.push_back(t); };
  WorldLoop loop(world, server, options, hooks);
  loop.Run(-1);
  ASSERT_EQ(clock.size(), 21u);  // 0 at the start, then 0.05 ... 1.0
  for (std::size_t i = 0; i < clock.size(); ++i) {
    EXPECT_EQ(clock[i], static_cast<std::int64_t>(i) * 50000000) << i;
  }
}

TEST(WorldLoop, StopsWhenTheShutdownFdIsReadable) {
  testing::TempDir dir;
  sim::World world(TwoRobotRoom(), sim::SimOptions{}, AtrvJr(), 1);
  WorldServer server(world, dir.path());
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  ASSERT_EQ(write(fds[1], "x", 1), 1);
  WorldLoop loop(world, server, WorldLoopOptions{}, WorldLoopHooks{});
  const WorldRunSummary s = loop.Run(fds[0]);
  EXPECT_FALSE(s.reached_max_sim_time);
  EXPECT_LT(s.sim_time_s, 0.5);
  close(fds[0]);
  close(fds[1]);
}

TEST(TruthLog, RoundTripsAndNamesTheBadLine) {
  testing::TempDir dir;
  {
    report::TruthLogWriter w(dir / "t.csv");
    w.Add({0.1, "r4", {{1.5, 2.5, 0.25}, {0.3, -0.1}, 4.5, 1}});
    w.Add({0.2, "r5", {{3.0, 1.0, -1.0}, {0.0, 0.0}, 0.0, 0}});
  }
  const auto rows = report::ReadTruthLog(dir / "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].robot, "r4");
  EXPECT_DOUBLE_EQ(rows[0].truth.pose.yaw_rad, 0.25);
  EXPECT_EQ(rows[0].truth.collisions, 1);
  EXPECT_DOUBLE_EQ(rows[1].t_s, 0.2);
  std::ofstream(dir / "t.csv", std::ios::app) << "0.3,r4,1,2\n";
  try {
    report::ReadTruthLog(dir / "t.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace overwatch::nodes::world
