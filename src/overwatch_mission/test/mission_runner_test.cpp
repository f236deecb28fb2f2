#include "overwatch/mission/mission_runner.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/mission/mission_report.hpp"

namespace overwatch::mission {
namespace {

using behavior::Inputs;
using behavior::Outputs;
using behavior::State;

// An empty 10 x 6 room, beacon on the east wall, both robots facing it.
const char* const kRoom = R"(
name: room
size: [10.0, 6.0]
endpoint: {at: [9.95, 3.0], facing_deg: 180, width: 0.6, squares: 4}
cover:
  - [[4.0, 1.0], [5.0, 1.0]]
robots:
  r4: [1.0, 2.0, 0]
  r5: [1.0, 4.0, 0]
)";

sim::Arena Room() { return sim::ParseArenaText(kRoom, "room.yaml"); }

// What a scripted robot saw on one Step.
struct Seen {
  std::int64_t now_ns;
  bool sonar;
  bool compass;
  bool frame0;
  bool frame1;
  std::vector<protocol::RobotMessage> inbox;
};

using Script = std::function<Outputs(const std::string& robot, const Inputs& in)>;

class Scripted : public Controller {
 public:
  Scripted(std::string name, Script script, std::map<std::string, std::vector<Seen>>& log)
      : name_(std::move(name)), script_(std::move(script)), log_(log) {}
  Outputs Step(const Inputs& in) override {
    log_[name_].push_back(Seen{in.now_ns, in.sonar.has_value(), in.compass_yaw_rad.has_value(),
                               in.frames[0].has_value(), in.frames[1].has_value(), in.inbox});
    return script_(name_, in);
  }

 private:
  std::string name_;
  Script script_;
  std::map<std::string, std::vector<Seen>>& log_;
};

struct Harness {
  std::map<std::string, std::vector<Seen>> log;
  ControllerFactory Factory(Script script) {
    return [this, script](const RobotSetup& setup) -> std::unique_ptr<Controller> {
      return std::make_unique<Scripted>(setup.name, script, log);
    };
  }
};

Outputs Hold(State state, double speed = 0, bool frames = false) {
  Outputs out;
  out.state = state;
  out.cmd_vel.linear_mps = speed;
  out.want_frames = {frames, frames};
  return out;
}

MissionOptions Short(double max_s) {
  robot::RobotConfig small = robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  small.camera.width_px = 64;
  small.camera.height_px = 48;
  MissionOptions options;
  options.max_sim_time_s = max_s;
  options.robots = small;
  return options;
}

TEST(MissionRunner, StepsBehaviorsAndSensorsAtTheirRates) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(1.0), 1, h.Factory([](const std::string&, const Inputs&) {
    return Hold(State::kWatch, 0, true);
  }));
  runner.Run();
  const auto& seen = h.log.at("r4");
  ASSERT_EQ(seen.size(), 20u);  // 0, 50, ..., 950 ms; the run ends at 1 s
  int sonar = 0;
  int compass = 0;
  int frames = 0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].now_ns, static_cast<std::int64_t>(i) * 50'000'000);
    sonar += seen[i].sonar;
    compass += seen[i].compass;
    frames += seen[i].frame0 && seen[i].frame1;
  }
  EXPECT_EQ(sonar, 10);
  EXPECT_EQ(compass, 20);
  EXPECT_EQ(frames, 10);
}

TEST(MissionRunner, RendersOnlyTheCamerasTheBehaviorAskedFor) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(1.0), 1, h.Factory([](const std::string&, const Inputs&) {
    Outputs out = Hold(State::kWatch);
    out.want_frames = {false, true};
    return out;
  }));
  runner.Run();
  int left = 0;
  int right = 0;
  for (const auto& s : h.log.at("r5")) {
    left += s.frame0;
    right += s.frame1;
  }
  EXPECT_EQ(left, 1);  // only the first camera tick, before the first Step said otherwise
  EXPECT_EQ(right, 10);
}

// r4 sends one message on its first Step; when does r5 get it?
std::int64_t FirstHeardNs(double delay_s) {
  const auto arena = Room();
  Harness h;
  MissionOptions options = Short(2.0);
  options.channel.delay_s = delay_s;
  MissionRunner runner(arena, options, 1, h.Factory([](const std::string& robot, const Inputs& in) {
    Outputs out = Hold(State::kWatch);
    if (robot == "r4" && in.now_ns == 0) out.outbox.push_back({"r4", "WATCHING 1", 0, 1});
    return out;
  }));
  runner.Run();
  for (const auto& s : h.log.at("r5")) {
    if (!s.inbox.empty()) return s.now_ns;
  }
  return -1;
}

TEST(MissionRunner, MessagesArriveOnTheNextBehaviorTickOrAfterTheDelay) {
  EXPECT_EQ(FirstHeardNs(0.0), 50'000'000);
  EXPECT_EQ(FirstHeardNs(0.12), 150'000'000);
}

TEST(MissionRunner, MessageDeliveryIsSymmetricInArenaOrder) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(0.2), 1, h.Factory([](const std::string& robot, const Inputs& in) {
    Outputs out = Hold(State::kWatch);
    if (in.now_ns == 0) out.outbox.push_back({robot, "WATCHING 1", 0, 1});
    return out;
  }));
  runner.Run();
  EXPECT_EQ(h.log.at("r4")[1].inbox.size(), 1u);
  EXPECT_EQ(h.log.at("r5")[1].inbox.size(), 1u);
  EXPECT_TRUE(h.log.at("r5")[0].inbox.empty());
}

TEST(MissionRunner, EndsWhenEveryRobotIsInEnd) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(100.0), 1, h.Factory([](const std::string&, const Inputs& in) {
    return Hold(in.now_ns >= 1'000'000'000 ? State::kEnd : State::kWatch);
  }));
  const MissionResult r = runner.Run();
  EXPECT_DOUBLE_EQ(r.sim_time_s, 1.0);
  EXPECT_FALSE(r.success);  // in END, but 8.9 m from the beacon
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_EQ(r.failures[0].kind, FailureKind::kNotAtEndpoint);
}

TEST(MissionRunner, TimesOutAtMaxSimTime) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(3.0), 1, h.Factory([](const std::string&, const Inputs&) {
    return Hold(State::kWatch);
  }));
  const MissionResult r = runner.Run();
  EXPECT_DOUBLE_EQ(r.sim_time_s, 3.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failures.at(0).kind, FailureKind::kTimedOut);
  EXPECT_EQ(r.robots.at(0).final_state, State::kWatch);
}

TEST(MissionRunner, SucceedsWhenBothEndNearTheBeaconWithoutCollisions) {
  // Robots that teleport are not available; instead use a generous radius around the starts.
  const auto arena = Room();
  Harness h;
  MissionOptions options = Short(10.0);
  options.endpoint_radius_m = 9.5;
  MissionRunner runner(arena, options, 1, h.Factory([](const std::string&, const Inputs&) {
    return Hold(State::kEnd);
  }));
  const MissionResult r = runner.Run();
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.robots.at(1).reached_endpoint);
}

TEST(MissionRunner, BothMovingCountsTimeBothRobotsDrive) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(4.0), 1, h.Factory([](const std::string&, const Inputs&) {
    return Hold(State::kBoundForward, 0.3);
  }));
  const MissionResult r = runner.Run();
  // Both accelerate at 1 m/s^2 to 0.3 m/s: moving (> 0.02 m/s) from about 0.02 s on.
  EXPECT_GT(r.both_moving_s, 3.8);
  EXPECT_LE(r.both_moving_s, 4.0);
  EXPECT_NEAR(r.robots.at(0).distance_m, 0.3 * 4.0 - 0.045, 0.05);
}

TEST(MissionRunner, OneRobotDrivingIsNotBothMoving) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(4.0), 1, h.Factory([](const std::string& robot, const Inputs&) {
    return robot == "r4" ? Hold(State::kBoundForward, 0.3) : Hold(State::kWatch);
  }));
  const MissionResult r = runner.Run();
  EXPECT_DOUBLE_EQ(r.both_moving_s, 0.0);
  EXPECT_GT(r.robots.at(0).distance_m, 1.0);
  EXPECT_DOUBLE_EQ(r.robots.at(1).distance_m, 0.0);
}

TEST(MissionRunner, DropHookOnTheChannelLosesThatMessage) {
  const auto arena = Room();
  Harness h;
  MissionRunner runner(arena, Short(1.0), 1, h.Factory([](const std::string& robot, const Inputs& in) {
    Outputs out = Hold(State::kWatch);
    if (robot == "r4") {
      const auto n = static_cast<std::uint32_t>(in.now_ns / 50'000'000 + 1);
      out.outbox.push_back({"r4", "WATCHING " + std::to_string(n), in.now_ns, n});
    }
    return out;
  }));
  runner.channel().DropNth(3);
  const MissionResult r = runner.Run();
  std::vector<std::uint32_t> heard;
  for (const auto& s : h.log.at("r5")) {
    for (const auto& m : s.inbox) heard.push_back(m.number);
  }
  ASSERT_GE(heard.size(), 5u);
  EXPECT_EQ(heard[0], 1u);
  EXPECT_EQ(heard[1], 2u);
  EXPECT_EQ(heard[2], 4u);
  EXPECT_EQ(r.messages.dropped, 1u);
}

TEST(MissionRunner, ProgressIsReportedAndEndsWithAFinalCall) {
  const auto arena = Room();
  Harness h;
  MissionOptions options = Short(5.0);
  options.progress_every_s = 1.0;
  MissionRunner runner(arena, options, 1, h.Factory([](const std::string&, const Inputs&) {
    return Hold(State::kWatch);
  }));
  std::vector<Progress> calls;
  runner.SetProgress([&calls](const Progress& p) { calls.push_back(p); });
  runner.Run();
  ASSERT_GE(calls.size(), 6u);
  EXPECT_TRUE(calls.back().final);
  EXPECT_DOUBLE_EQ(calls.back().sim_time_s, 5.0);
  EXPECT_EQ(calls.front().states.size(), 2u);
}

TEST(MissionRunner, RealtimeFactorPacesTheRunToTheWallClock) {
  const auto arena = Room();
  Harness h;
  MissionOptions options = Short(1.0);
  options.realtime_factor = 10.0;  // 1 s of sim time may not take less than 0.1 s
  MissionRunner runner(arena, options, 1, h.Factory([](const std::string&, const Inputs&) {
    return Hold(State::kWatch);
  }));
  EXPECT_GE(runner.Run().wall_time_s, 0.099);
}

TEST(MissionRunner, RejectsInvalidOptions) {
  const auto arena = Room();
  MissionOptions options = Short(1.0);
  options.rates.behavior_hz = 0;
  EXPECT_THROW(MissionRunner(arena, options, 1), std::invalid_argument);
  EXPECT_THROW(MissionRunner(arena, MissionOptions{}, 1), std::invalid_argument);  // no robot config
}

nlohmann::json Comparable(const MissionResult& r, const MissionOptions& options) {
  nlohmann::json j = ReportJson(r, options);
  j.erase("wall_time_s");
  j.erase("pictures");
  return j;
}

TEST(MissionRunner, SameSeedGivesTheSameReportWithOrWithoutPictures) {
  const auto arena = Room();
  const MissionOptions options = Short(20.0);
  MissionRunner a(arena, options, 3);
  MissionRunner b(arena, options, 3, DefaultControllerFactory(),
                  ::testing::TempDir() + "/mission_runner_pictures");
  const auto ja = Comparable(a.Run(), options);
  const auto rb = b.Run();
  EXPECT_EQ(ja, Comparable(rb, options));
  EXPECT_FALSE(rb.arena_map_png.empty());
  MissionRunner c(arena, options, 4);
  EXPECT_NE(ja, Comparable(c.Run(), options));
}

}  // namespace
}  // namespace overwatch::mission
