// The top-level state machine (ARL-MR-589 Figure 1) driven with scripted companion messages.
#include "overwatch/core/behavior/bounding_behavior.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "test_world.hpp"
#include "robot_fixture.hpp"

namespace overwatch::behavior {
namespace {

using protocol::MakeMessage;
using protocol::MessageType;
using protocol::ParseMessage;
using testing::TestBeacon;
using testing::TestScene;
using testing::TestWorld;

TestScene Room(bool with_cover) {
  TestScene scene;
  scene.walls.push_back({{10.05, -4.0}, {10.05, 4.0}, false});
  scene.walls.push_back({{-2.0, -4.0}, {10.05, -4.0}, false});
  scene.walls.push_back({{-2.0, 4.0}, {10.05, 4.0}, false});
  if (with_cover) scene.walls.push_back({{3.8, -0.9}, {5.0, -0.9}, true});
  scene.beacon = TestBeacon{{10.0, 0.0}, M_PI, 0.6, 0.5};
  return scene;
}

class Rig {
 public:
  explicit Rig(TestScene scene, Pose2D start = Pose2D{0, 0, 0},
               std::vector<std::string> teammates = {"r5"})
      : options_(Options(std::move(teammates))),
        world_(std::move(scene), start, options_.robot),
        behavior_(options_) {}

  static BehaviorOptions Options(std::vector<std::string> teammates = {"r5"}) {
    BehaviorOptions o;
    o.robot_name = "r4";
    o.teammates = std::move(teammates);
    o.robot = AtrvJrConfig();
    return o;
  }

  // Queues a companion message for the next tick.
  void Tell(const std::string& text) { TellFrom("r5", text); }
  // The same from any teammate, numbered in that sender's own sequence.
  void TellFrom(const std::string& sender, const std::string& text) {
    world_.inbox.push_back(MakeMessage(sender, text, world_.now_ns(), ++numbers_[sender]));
  }
  void Repeat(const std::string& text, std::uint32_t number) {
    world_.inbox.push_back(MakeMessage("r5", text, world_.now_ns(), number));
  }

  // One 20 Hz tick (frames at 10 Hz).
  const Outputs& Tick() {
    const bool frames_due = (ticks_++ % 2) == 0;
    last_ = behavior_.Step(world_.Sense(last_.want_frames, frames_due));
    world_.Apply(last_, 0.05);
    for (const auto& m : last_.outbox) sent_.push_back(m);
    return last_;
  }
  // Ticks until pred holds or limit_s of sim time passed; returns whether it held.
  bool RunUntil(const std::function<bool(const Outputs&)>& pred, double limit_s) {
    for (int i = 0; i < static_cast<int>(limit_s * 20); ++i) {
      if (pred(Tick())) return true;
    }
    return false;
  }
  void Run(double seconds) {
    RunUntil([](const Outputs&) { return false; }, seconds);
  }

  // Sent texts of one type since the start.
  std::vector<protocol::RobotMessage> Sent(MessageType type) const {
    std::vector<protocol::RobotMessage> out;
    for (const auto& m : sent_) {
      if (ParseMessage(m.text).type == type) out.push_back(m);
    }
    return out;
  }
  double t_s() const { return world_.now_ns() * 1e-9; }

  BehaviorOptions options_;
  TestWorld world_;
  BoundingBehavior behavior_;
  Outputs last_;
  std::vector<protocol::RobotMessage> sent_;
  std::map<std::string, std::uint32_t> numbers_;  // the last message number of each sender
  int ticks_ = 0;
};

bool Moving(const Outputs& o) {
  return std::abs(o.cmd_vel.linear_mps) > 1e-9 || std::abs(o.cmd_vel.angular_radps) > 1e-9;
}

// Brings the rig's robot into WATCH as the nearer robot.
void MakeWatcher(Rig& rig) {
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 10));
  rig.Tell("READY 30.00");
  ASSERT_TRUE(rig.RunUntil([](const Outputs& o) { return o.state == State::kWatch; }, 1));
}

TEST(BoundingBehavior, StartsInStartAndAnnouncesItsRange) {
  Rig rig(Room(false));
  EXPECT_EQ(rig.Tick().state, State::kStart);
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 10));
  const auto ready = ParseMessage(rig.Sent(MessageType::kReady).front().text);
  ASSERT_TRUE(ready.argument);
  EXPECT_NEAR(*ready.argument, 10.0, 1.0);
  rig.Run(3);
  EXPECT_EQ(rig.last_.state, State::kStart);  // alone, it never leaves START
  for (const auto& m : rig.Sent(MessageType::kReady))
    EXPECT_EQ(m.text, rig.Sent(MessageType::kReady)[0].text);
}

// Issue 11: a beacon 19 m away (8 px wide) was sighted only now and then, never five times, and
// both robots waited in START for ever.
TEST(BoundingBehavior, AFewSightingsOfAFarBeaconStillGiveAStartRange) {
  Rig rig(Room(false));
  ASSERT_TRUE(rig.RunUntil([&](const Outputs&) { return rig.behavior_.world().endpoint_sightings() >= 1; }, 10));
  rig.world_.scene().beacon.reset();  // not seen again
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 25));
  const auto ready = ParseMessage(rig.Sent(MessageType::kReady).front().text);
  ASSERT_TRUE(ready.argument);
  EXPECT_NEAR(*ready.argument, 10.0, 1.5);
  EXPECT_GE(rig.t_s(), 15.0);  // five sightings are still waited for first
}

TEST(BoundingBehavior, FartherRobotBoundsFirst) {
  Rig rig(Room(false));
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 10));
  EXPECT_EQ(rig.last_.bound_phase, BoundPhase::kFinished);  // START: no bound under way
  rig.Tell("READY 4.00");
  ASSERT_TRUE(rig.RunUntil([](const Outputs& o) { return o.state == State::kBoundForward; }, 1));
  EXPECT_TRUE(rig.last_.state_changed);
  EXPECT_EQ(rig.Sent(MessageType::kMoving).back().text, "MOVING 0");
  // The outputs say which phase of the bound is under way (the runners log its changes).
  EXPECT_NE(rig.last_.bound_phase, BoundPhase::kFinished);
}

TEST(BoundingBehavior, NearerRobotWatchesAndNeverMovesOnItsOwn) {
  Rig rig(Room(false));
  MakeWatcher(rig);
  EXPECT_EQ(rig.Sent(MessageType::kWatching).back().text, "WATCHING 0");
  const Pose2D before = rig.world_.pose();
  std::uint32_t reused = rig.numbers_["r5"];
  for (int second = 0; second < 60; ++second) {
    rig.Tell("MOVING 0");
    rig.Tell("WATCHING 0");            // stale: turn 0 is the one it issued
    rig.Repeat("WATCHING 5", reused);  // a duplicate number: dropped
    rig.Tell("READY 2.00");
    rig.Tell("DANGER 10.00");
    ASSERT_FALSE(
        rig.RunUntil([](const Outputs& o) { return Moving(o) || o.state != State::kWatch; }, 1.0))
        << "moved at " << rig.t_s() << " s";
  }
  EXPECT_DOUBLE_EQ(rig.world_.pose().x_m, before.x_m);
  EXPECT_DOUBLE_EQ(rig.world_.pose().yaw_rad, before.yaw_rad);
}

TEST(BoundingBehavior, NewerWatchingStartsTheBoundAndIsAnswered) {
  Rig rig(Room(false));
  MakeWatcher(rig);
  rig.Tell("WATCHING 1");
  ASSERT_TRUE(rig.RunUntil([](const Outputs& o) { return o.state == State::kBoundForward; }, 0.2));
  EXPECT_EQ(rig.Sent(MessageType::kMoving).back().text, "MOVING 1");
  EXPECT_EQ(rig.behavior_.coordinator().turn(), 1);
}

TEST(BoundingBehavior, WatchingIsReannouncedAboutEverySecond) {
  Rig rig(Room(false));
  MakeWatcher(rig);
  const std::size_t before = rig.Sent(MessageType::kWatching).size();
  rig.Run(10.0);
  const auto all = rig.Sent(MessageType::kWatching);
  const std::size_t during = all.size() - before;
  EXPECT_GE(during, 9u);
  EXPECT_LE(during, 11u);
  for (std::size_t i = before + 1; i < all.size(); ++i) {
    EXPECT_NEAR((all[i].stamp_ns - all[i - 1].stamp_ns) * 1e-9, 1.0, 0.051);
  }
}

// Bounds as the first mover once every teammate is READY (r5 at 4 m, the others at 6 m: all
// nearer the endpoint than r4's 10 m), cruises toward the waypoint, then hears DANGER from
// `warner`: the commanded speed must rise above normal within one second.
void ExpectDangerFromRaisesTheSpeed(Rig& rig, const std::string& warner) {
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 10));
  rig.Tell("READY 4.00");
  for (const std::string& mate : rig.options_.teammates) {
    if (mate != "r5") rig.TellFrom(mate, "READY 6.00");
  }
  ASSERT_TRUE(rig.RunUntil(
      [&](const Outputs& o) {
        return rig.behavior_.bound_phase() == BoundPhase::kToWaypoint &&
               o.cmd_vel.linear_mps > 0.25;
      },
      40));
  rig.Run(1.0);
  EXPECT_NEAR(rig.last_.cmd_vel.linear_mps, rig.options_.normal_speed_mps, 0.02);
  rig.TellFrom(warner, "DANGER 45.00");
  const double t0 = rig.t_s();
  ASSERT_TRUE(rig.RunUntil(
      [&](const Outputs& o) { return o.cmd_vel.linear_mps > rig.options_.normal_speed_mps + 0.1; },
      1.0));
  EXPECT_LE(rig.t_s() - t0, 1.0);
  EXPECT_TRUE(rig.behavior_.danger_active());
}

TEST(BoundingBehavior, DangerRaisesTheCommandedSpeedWithinOneSecond) {
  Rig rig(Room(false));
  ExpectDangerFromRaisesTheSpeed(rig, "r5");
}

// Issue 12: in a trio, the DANGER of the watcher that is not the mover's designated successor
// (r6 here; r5 is nearer the endpoint and bounds next) raises the mover's speed as r5's would.
TEST(BoundingBehavior, ADangerFromAnyWatcherOfATrioRaisesTheSpeed) {
  Rig rig(Room(false), Pose2D{0, 0, 0}, {"r5", "r6"});
  ExpectDangerFromRaisesTheSpeed(rig, "r6");
}

TEST(BoundingBehavior, OnStoppedTheWatcherFinishesAloneAndEnds) {
  Rig rig(Room(false));
  MakeWatcher(rig);
  rig.Tell("STOPPED");
  ASSERT_TRUE(rig.RunUntil([](const Outputs& o) { return o.state == State::kBoundForward; }, 0.2));
  ASSERT_TRUE(rig.RunUntil([](const Outputs& o) { return o.state == State::kEnd; }, 90));
  rig.Run(1.5);
  EXPECT_FALSE(rig.Sent(MessageType::kStopped).empty());
  EXPECT_LT((rig.world_.pose().position() - Eigen::Vector2d(10.0, 0.0)).norm(), 1.5);
  EXPECT_FALSE(Moving(rig.last_));
}

// Issue 11: a robot that never sighted the beacon (medium_2026_101: r5's every search failed,
// 12-20 times) is given its teammate's estimate, ENDPOINT, while it reports no range.
TEST(BoundingBehavior, SendsItsOwnEndpointWhileATeammateHasNoRange) {
  Rig rig(Room(false));
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 10));
  EXPECT_TRUE(rig.Sent(MessageType::kEndpoint).empty());  // the teammate said nothing yet
  rig.Tell("READY");  // r5 has not found the beacon: it is the farther, r4 watches
  ASSERT_TRUE(rig.RunUntil(
      [&](const Outputs&) { return !rig.Sent(MessageType::kEndpoint).empty(); }, 2.5));
  const auto endpoint = ParseMessage(rig.Sent(MessageType::kEndpoint).front().text).point;
  ASSERT_TRUE(endpoint);
  EXPECT_NEAR(endpoint->x_m, 10.0, 1.0);  // the beacon, in the frame odometry starts in
  EXPECT_NEAR(endpoint->y_m, 0.0, 0.2);
  rig.Run(5);
  const std::size_t sent = rig.Sent(MessageType::kEndpoint).size();
  EXPECT_GE(sent, 3u);  // re-announced every position period (2 s)
  rig.Tell("READY 7.50");  // r5's first range: it has an estimate now
  rig.Run(1);
  const std::size_t after_range = rig.Sent(MessageType::kEndpoint).size();
  rig.Run(6);
  EXPECT_EQ(rig.Sent(MessageType::kEndpoint).size(), after_range);
  EXPECT_LE(after_range, sent + 1);
}

TEST(BoundingBehavior, ARobotThatNeverSawTheBeaconBoundsToTheTeammatesEndpoint) {
  TestScene scene = Room(true);
  scene.beacon.reset();  // hidden from this robot all along
  Rig rig(scene);
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 60));
  EXPECT_FALSE(ParseMessage(rig.Sent(MessageType::kReady).front().text).argument);
  EXPECT_FALSE(rig.behavior_.world().endpoint());
  // Neither says a range, so r4 bounds first (by name), and r5 counts as a teammate without a
  // range, to whom r4 would send ENDPOINT if it had an own estimate. (A robot with no range
  // never sends ENDPOINT; r5 does here to check that a borrowed estimate is not passed on.)
  rig.Tell("READY");
  rig.Tell("ENDPOINT 10.30 0.40");  // off the truth (10, 0) by the teammate's drift
  ASSERT_TRUE(rig.RunUntil([](const Outputs& o) { return o.state == State::kBoundForward; }, 1));
  ASSERT_TRUE(rig.behavior_.world().endpoint());
  EXPECT_TRUE(rig.behavior_.world().endpoint_borrowed());
  EXPECT_NEAR(rig.behavior_.world().endpoint()->x(), 10.3, 1e-9);
  bool searched = false;
  ASSERT_TRUE(rig.RunUntil(
      [&](const Outputs& o) {
        searched = searched || o.bound_phase == BoundPhase::kSearch;
        return o.bound_phase == BoundPhase::kToWall;
      },
      40));
  EXPECT_FALSE(searched);  // oriented toward the teammate's endpoint and scanned for cover
  // The teammate's newer estimate replaces the borrowed one; a borrowed estimate is never
  // passed on as ENDPOINT, but it is reported as a position (BEARING, and the range), so that
  // the leapfrog does not count this robot as the farthest behind.
  rig.Tell("ENDPOINT 10.10 0.10");
  rig.Tell("WATCHING 0");  // r5 past START: position reports may go out from here on
  rig.Run(3);
  EXPECT_NEAR(rig.behavior_.world().endpoint()->x(), 10.1, 1e-9);
  EXPECT_TRUE(rig.Sent(MessageType::kEndpoint).empty());
  EXPECT_FALSE(rig.Sent(MessageType::kBearing).empty());
}

TEST(BoundingBehavior, BoundsToCoverStopsThenHandsOff) {
  Rig rig(Room(true));
  ASSERT_TRUE(
      rig.RunUntil([&](const Outputs&) { return !rig.Sent(MessageType::kReady).empty(); }, 10));
  rig.Tell("READY 4.00");
  bool moving_when_handed_off = true;
  ASSERT_TRUE(rig.RunUntil(
      [&](const Outputs& o) {
        for (const auto& m : o.outbox) {
          if (m.text == "WATCHING 1") {
            moving_when_handed_off = Moving(o) || std::abs(rig.world_.last_cmd().linear_mps) > 0;
            return true;
          }
        }
        return false;
      },
      90));
  EXPECT_FALSE(moving_when_handed_off);
  EXPECT_EQ(rig.last_.state, State::kWatch);
  ASSERT_TRUE(rig.behavior_.cover());
  // Parked beside the cover wall (y = -0.9, x 3.8..5.0).
  const Pose2D p = rig.world_.pose();
  EXPECT_GT(p.x_m, 3.6);
  EXPECT_LT(p.x_m, 5.1);
  EXPECT_NEAR(p.y_m, -0.3, 0.25);
}

}  // namespace
}  // namespace overwatch::behavior
