// The DDS-free logic of the bridge and behavior nodes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "overwatch/nodes/behavior/behavior_driver.hpp"
#include "overwatch/nodes/behavior/command_heartbeat.hpp"
#include "overwatch/nodes/behavior/companion_monitor.hpp"
#include "overwatch/nodes/behavior/resume_guard.hpp"
#include "overwatch/nodes/behavior/team_monitor.hpp"
#include "overwatch/nodes/bridge/command_watchdog.hpp"

namespace overwatch::nodes {
namespace {

constexpr std::int64_t kMs = 1000000;
using behavior::State;
using report::EndReason;

TEST(CommandWatchdog, StopsOnceAfterTheDeadlineAndRearmsOnACommand) {
  CommandWatchdog w(500 * kMs);
  EXPECT_FALSE(w.StopDue(10000 * kMs));  // never commanded: nothing to stop
  w.OnCommand(1000 * kMs);
  EXPECT_FALSE(w.StopDue(1499 * kMs));
  EXPECT_TRUE(w.StopDue(1500 * kMs));
  EXPECT_TRUE(w.stopped());
  EXPECT_FALSE(w.StopDue(1600 * kMs));  // once per silence
  w.OnCommand(1700 * kMs);
  EXPECT_FALSE(w.stopped());
  EXPECT_FALSE(w.StopDue(2100 * kMs));
  EXPECT_TRUE(w.StopDue(2200 * kMs));
  EXPECT_EQ(w.stops(), 2);
}

// What the nodes sleep until: the watchdog's stop, the heartbeat's next repeat.
TEST(CommandDeadlines, WatchdogAndHeartbeatSayWhenTheyAreNextDue) {
  CommandWatchdog w(500 * kMs);
  EXPECT_EQ(w.due_ns(), std::nullopt);  // nothing commanded: nothing to wake for
  w.OnCommand(1000 * kMs);
  EXPECT_EQ(w.due_ns(), std::optional<std::int64_t>(1500 * kMs));
  EXPECT_TRUE(w.StopDue(1500 * kMs));
  EXPECT_EQ(w.due_ns(), std::nullopt);  // stopped: due again only after a command
  const ResumeGuard guard(ResumeGuardOptions{}, {"r5"});
  CommandHeartbeat h(100 * kMs, 500 * kMs, 1000 * kMs, guard);
  EXPECT_EQ(h.next_due_ns(), std::numeric_limits<std::int64_t>::max());  // no clock: never
  h.OnClockSample(2000 * kMs);
  h.OnPublished(2000 * kMs);
  EXPECT_EQ(h.next_due_ns(), 2100 * kMs);
  EXPECT_EQ(h.Due(2099 * kMs), Repeat::kNothing);
  EXPECT_NE(h.Due(2100 * kMs), Repeat::kNothing);
}

// The node repeats its last commands every 100 ms while the clock is live, a stop once no clock
// sample came for 500 ms (a robot cut off from sim time must not drive on blind), and its
// commands again when the clock is back.
ResumeGuardOptions Hold() {
  ResumeGuardOptions o;
  o.settle_ns = 500 * kMs;
  o.deadline_ns = 3000 * kMs;
  return o;
}

TEST(CommandHeartbeat, RepeatsTheLastCommandsOnlyWhileTheClockIsLive) {
  const ResumeGuard guard(Hold(), {"r5"});
  CommandHeartbeat h(100 * kMs, 500 * kMs, 1000 * kMs, guard);
  EXPECT_EQ(h.Due(1000 * kMs), Repeat::kNothing);  // no clock yet: nothing commanded
  h.OnClockSample(1000 * kMs);
  h.OnPublished(1000 * kMs);
  EXPECT_EQ(h.Due(1099 * kMs), Repeat::kNothing);
  EXPECT_EQ(h.Due(1100 * kMs), Repeat::kLastCommands);
  h.OnPublished(1100 * kMs);
  h.OnClockSample(1150 * kMs);
  EXPECT_EQ(h.Due(1600 * kMs), Repeat::kLastCommands);  // 450 ms since the clock: still live
  h.OnPublished(1600 * kMs);
  EXPECT_FALSE(h.clock_stale(1649 * kMs));
  EXPECT_TRUE(h.clock_stale(1650 * kMs));
  EXPECT_EQ(h.Due(1700 * kMs), Repeat::kStop);
  h.OnPublished(1700 * kMs);
  EXPECT_EQ(h.Due(1750 * kMs), Repeat::kNothing);
  EXPECT_EQ(h.Due(6000 * kMs), Repeat::kStop);  // for as long as the clock stays away
  h.OnClockSample(6010 * kMs);
  h.OnPublished(6010 * kMs);
  EXPECT_EQ(h.Due(6110 * kMs), Repeat::kLastCommands);
}

// A node whose loop did not run for more than the gap (1 s: frozen, starved) holds the robot
// stopped from the moment it runs again for as long as its ResumeGuard holds (the guard owns the
// hold; the heartbeat only asks it), and then until a tick has published new commands: the
// commands from before the gap are never repeated. Short gaps hold nothing.
TEST(CommandHeartbeat, HoldsTheRobotStoppedWhileTheResumeGuardHolds) {
  ResumeGuard guard(Hold(), {"r5"});
  CommandHeartbeat h(100 * kMs, 500 * kMs, 1000 * kMs, guard);
  EXPECT_FALSE(h.OnLoop(0));
  h.OnClockSample(0);
  h.OnPublished(0);
  for (std::int64_t t = 5; t <= 1000; t += 5) EXPECT_FALSE(h.OnLoop(t * kMs));
  // Frozen 3 s, just after publishing: the clock samples that waited in the reader come in with
  // the first run, and the stop is due at once.
  h.OnPublished(1000 * kMs);
  ASSERT_TRUE(h.OnLoop(4000 * kMs));
  guard.Start(4000 * kMs);  // what the node does on a gap
  h.OnClockSample(4000 * kMs);
  EXPECT_EQ(h.Due(4000 * kMs), Repeat::kStop);
  h.OnPublished(4000 * kMs);
  EXPECT_FALSE(h.OnLoop(4005 * kMs));  // running again: no new gap, the hold lasts
  h.OnClockSample(6900 * kMs);
  EXPECT_EQ(h.Due(6950 * kMs), Repeat::kStop);  // however long: until the guard ends it
  h.OnPublished(6950 * kMs);
  ASSERT_EQ(guard.Poll(7000 * kMs, {{"r5", CompanionStatus::kAlive}}), ResumeVerdict::kPresumeLost);
  EXPECT_EQ(h.Due(7050 * kMs), Repeat::kStop);  // no tick yet: the old commands stay unsaid
  h.OnTick();
  h.OnPublished(7060 * kMs);
  EXPECT_EQ(h.Due(7160 * kMs), Repeat::kLastCommands);
  // A second gap: a stop at once; while the guard holds, even a tick's commands are not
  // repeated (the node does not tick then; the heartbeat does not rely on it).
  ASSERT_TRUE(h.OnLoop(8200 * kMs));
  guard.Start(8200 * kMs);
  EXPECT_EQ(h.Due(8200 * kMs), Repeat::kStop);
  h.OnPublished(8200 * kMs);
  h.OnTick();
  EXPECT_EQ(h.Due(8300 * kMs), Repeat::kStop);
}

protocol::RobotMessage Msg(const std::string& text, std::uint32_t n) {
  return protocol::MakeMessage("r5", text, 0, n);
}

TEST(CompanionMonitor, LivelinessAndStoppedDecideTheStatus) {
  CompanionMonitor m(60000 * kMs, 30000 * kMs);
  m.OnLiveliness(0);
  EXPECT_EQ(m.status(), CompanionStatus::kNotSeen);  // never alive: not lost
  m.OnLiveliness(1);
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);
  m.OnLiveliness(0);
  EXPECT_EQ(m.status(), CompanionStatus::kLost);
  m.OnLiveliness(1);
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);  // restarted
  m.OnMessage(Msg("garbage \x01", 3));
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);
  m.OnMessage(Msg("STOPPED", 4));
  EXPECT_EQ(m.status(), CompanionStatus::kFinished);
  m.OnLiveliness(0);
  EXPECT_EQ(m.status(), CompanionStatus::kFinished);  // ended, then left: not lost
}

// A companion never seen within `never_seen` of the first OnTime (it exited before this node
// discovered it) is lost; so is one silent for `silence` after its first message (before it, a
// companion in START may have nothing to say). A writer count that merely stays up does not
// undo the loss; one that rose from 0 (restarted) does.
TEST(CompanionMonitor, NeverSeenOrSilentTooLongIsLost) {
  CompanionMonitor never(10000 * kMs, 5000 * kMs);
  never.OnTime(2000 * kMs);  // the start
  never.OnLiveliness(0);
  never.OnTime(11999 * kMs);
  EXPECT_EQ(never.status(), CompanionStatus::kNotSeen);
  never.OnTime(12000 * kMs);
  EXPECT_EQ(never.status(), CompanionStatus::kLost);

  CompanionMonitor m(10000 * kMs, 5000 * kMs);
  m.OnTime(0);
  m.OnLiveliness(1);
  m.OnTime(1000 * kMs);
  m.OnTime(5999 * kMs);
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);  // no message yet: no silence (START)
  m.OnMessage(Msg("WATCHING 3", 1));
  m.OnTime(6000 * kMs);       // heard at 6 s
  m.OnTime(10999 * kMs);
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);
  m.OnLiveliness(1);
  m.OnTime(11000 * kMs);
  EXPECT_EQ(m.status(), CompanionStatus::kLost);  // its writer alive, its loop silent
  m.OnLiveliness(1);
  m.OnMessage(Msg("WATCHING 3", 2));
  EXPECT_EQ(m.status(), CompanionStatus::kLost);
  m.OnLiveliness(0);
  m.OnLiveliness(1);          // restarted
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);
  m.OnTime(12000 * kMs);
  EXPECT_EQ(m.status(), CompanionStatus::kAlive);

  CompanionMonitor done(10000 * kMs, 5000 * kMs);
  done.OnTime(0);
  done.OnMessage(Msg("STOPPED", 1));
  done.OnTime(100000 * kMs);
  EXPECT_EQ(done.status(), CompanionStatus::kFinished);  // no loss after a finish

  CompanionMonitor presumed(10000 * kMs, 5000 * kMs);
  presumed.OnPresumedLost();
  EXPECT_EQ(presumed.status(), CompanionStatus::kNotSeen);  // nothing known to be stale
  presumed.OnLiveliness(1);
  presumed.OnPresumedLost();
  EXPECT_EQ(presumed.status(), CompanionStatus::kAlive);  // alive but not talking yet (START)
  presumed.OnMessage(Msg("READY 3.5", 1));
  presumed.OnPresumedLost();
  EXPECT_EQ(presumed.status(), CompanionStatus::kLost);
}

// Each teammate judged on its own line: one lost is reported once (a leaving is final, even if
// its line comes back); all_done once every teammate finished or is lost; all_lost only when
// every one is lost.
TEST(TeamMonitor, JudgesEachTeammateOnItsOwnAndReportsALossOnce) {
  TeamMonitor t({"r5", "r6"}, 10000 * kMs, 5000 * kMs);
  t.OnTime(0);
  t.OnLiveliness("r5", 1);
  t.OnLiveliness("r6", 1);
  t.OnLiveliness("r7", 0);  // a stranger: ignored
  EXPECT_EQ(t.status("r5"), CompanionStatus::kAlive);
  EXPECT_TRUE(t.TakeNewlyLost().empty());
  t.OnLiveliness("r6", 0);
  EXPECT_EQ(t.status("r5"), CompanionStatus::kAlive);
  EXPECT_EQ(t.status("r6"), CompanionStatus::kLost);
  EXPECT_EQ(t.TakeNewlyLost(), std::vector<std::string>{"r6"});
  EXPECT_TRUE(t.TakeNewlyLost().empty());
  EXPECT_FALSE(t.all_done());
  EXPECT_FALSE(t.all_lost());
  EXPECT_EQ(t.Summary(), "r5 ALIVE, r6 LOST");
  t.OnLiveliness("r6", 1);  // restarted: alive again, but not reported a second time
  t.OnLiveliness("r6", 0);
  EXPECT_TRUE(t.TakeNewlyLost().empty());
  // r5 silent 5 s after its first message: lost by silence, at that OnTime.
  t.OnMessage("r5", Msg("WATCHING 2 r4", 1));
  t.OnTime(1000 * kMs);
  t.OnTime(5999 * kMs);
  EXPECT_TRUE(t.TakeNewlyLost().empty());
  t.OnTime(6000 * kMs);
  EXPECT_EQ(t.TakeNewlyLost(), std::vector<std::string>{"r5"});
  EXPECT_TRUE(t.all_lost());
  EXPECT_TRUE(t.all_done());
  const TeamStatus st = t.statuses();
  EXPECT_EQ(st.at("r5"), CompanionStatus::kLost);

  TeamMonitor f({"r5", "r6"}, 10000 * kMs, 5000 * kMs);
  f.OnMessage("r5", Msg("STOPPED 4 r6", 1));
  f.OnLiveliness("r6", 1);
  f.OnPresumedLost("r6");  // alive but said nothing yet: nothing to be stale about
  EXPECT_FALSE(f.all_done());
  f.OnMessage("r6", Msg("MOVING 4", 1));
  f.OnPresumedLost("r6");
  EXPECT_TRUE(f.all_done());
  EXPECT_FALSE(f.all_lost());  // one finished: not alone
}

// A controller that reports a fixed state sequence, one per tick, and records its inputs.
class Scripted : public behavior::Controller {
 public:
  Scripted(std::vector<State> states, std::vector<behavior::Inputs>* seen)
      : states_(std::move(states)), seen_(seen) {}
  behavior::Outputs Step(const behavior::Inputs& in) override {
    seen_->push_back(in);
    behavior::Outputs out;
    out.state = states_[std::min(step_++, states_.size() - 1)];
    out.want_frames = {true, false};
    out.cmd_vel.linear_mps = 0.2;
    return out;
  }

 private:
  std::vector<State> states_;
  std::vector<behavior::Inputs>* seen_;
  std::size_t step_ = 0;
};

BehaviorNodeOptions Options() {
  BehaviorNodeOptions o;
  o.robot = "r4";
  o.team = {"r5"};
  o.linger_s = 1.0;
  o.max_sim_time_s = 100;
  return o;
}

TEST(BehaviorDriver, TicksAtTheBehaviorRateWithWhatArrivedSinceTheLastTick) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Options(), std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
  EXPECT_TRUE(d.Step(0).outputs.has_value());  // t = 0 is a tick
  d.OnCompass(0.5);
  d.OnCompass(0.7);
  d.OnTeammateMessage("r5", Msg("MOVING 1", 1));
  d.OnTeammateMessage("r5", Msg("BEARING 10", 2));
  EXPECT_FALSE(d.Step(10 * kMs).outputs.has_value());
  EXPECT_FALSE(d.Step(49 * kMs).outputs.has_value());
  ASSERT_TRUE(d.Step(50 * kMs).outputs.has_value());  // 20 Hz
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].now_ns, 50 * kMs);
  EXPECT_EQ(seen[1].compass_yaw_rad, 0.7);  // newest wins
  ASSERT_EQ(seen[1].inbox.size(), 2u);      // messages all, in order
  EXPECT_EQ(seen[1].inbox[1].number, 2u);
  EXPECT_TRUE(d.Step(100 * kMs).outputs.has_value());
  EXPECT_FALSE(seen[2].compass_yaw_rad.has_value());  // consumed
}

TEST(BehaviorDriver, FramesOnlyForCamerasTheBehaviorWants) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Options(), std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
  d.Step(0);  // the scripted behavior wants camera 0 only
  robot::CameraFrame f;
  f.rgb = cv::Mat(2, 2, CV_8UC3);
  d.OnFrame(0, f);
  d.OnFrame(1, f);
  d.Step(50 * kMs);
  EXPECT_TRUE(seen[1].frames[0].has_value());
  EXPECT_FALSE(seen[1].frames[1].has_value());
}

map::CoverSighting CoverFrom(const std::string& robot) {
  return {robot, 1, {1.0, 2.0}, {3.0, 2.0}, false, false, 2.0};
}

TEST(BehaviorDriver, CoverSightingsReachTheBehaviorOnlyFromTeammatesAndOnlyWhenShared) {
  for (const bool share : {false, true}) {
    SCOPED_TRACE(share ? "sharing on" : "sharing off");
    std::vector<behavior::Inputs> seen;
    BehaviorNodeOptions o = Options();
    o.team = {"r5", "r6"};
    o.share_cover = share;
    BehaviorDriver d(o, std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
    d.Step(0);
    d.OnTeammateCover({CoverFrom("r6"), CoverFrom("r9"), CoverFrom("r4"), CoverFrom("r5")});
    d.Step(50 * kMs);
    ASSERT_EQ(seen.size(), 2u);
    if (!share) {
      EXPECT_TRUE(seen[1].cover_inbox.empty());
      EXPECT_EQ(d.cover_not_teammate(), 0u);
      continue;
    }
    ASSERT_EQ(seen[1].cover_inbox.size(), 2u);  // in arrival order
    EXPECT_EQ(seen[1].cover_inbox[0].robot, "r6");
    EXPECT_EQ(seen[1].cover_inbox[1].robot, "r5");
    EXPECT_EQ(d.cover_not_teammate(), 2u);  // r9 (a stranger) and r4 (itself)
    d.Step(100 * kMs);
    EXPECT_TRUE(seen[2].cover_inbox.empty());  // consumed
  }
}

TEST(BehaviorDriver, EndsWhenBothAreDoneAfterLingering) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Options(), std::make_unique<Scripted>(
                                  std::vector<State>{State::kBoundForward, State::kEnd}, &seen));
  d.OnTeammateLiveliness("r5", 1);
  d.Step(0);
  EXPECT_FALSE(d.Step(50 * kMs).end);  // END, companion still working
  EXPECT_FALSE(d.Step(2000 * kMs).end);
  d.OnTeammateMessage("r5", Msg("STOPPED", 9));
  EXPECT_FALSE(d.Step(2050 * kMs).end);  // linger starts
  EXPECT_FALSE(d.Step(3000 * kMs).end);
  const DriverStep last = d.Step(3050 * kMs);
  ASSERT_TRUE(last.end);
  EXPECT_EQ(*last.end, EndReason::kMissionDone);
  EXPECT_FALSE(d.Step(3100 * kMs).outputs);  // nothing after the end
}

TEST(BehaviorDriver, ALostCompanionBeforeEndStopsTheRobot) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Options(), std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
  d.OnTeammateLiveliness("r5", 1);
  EXPECT_FALSE(d.Step(0).end);
  d.OnTeammateLiveliness("r5", 0);
  const DriverStep s = d.Step(50 * kMs);
  ASSERT_TRUE(s.end);
  EXPECT_EQ(*s.end, EndReason::kCompanionLost);
}

TEST(BehaviorDriver, ALostCompanionAfterEndIsAFinish) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Options(), std::make_unique<Scripted>(std::vector<State>{State::kEnd}, &seen));
  d.OnTeammateLiveliness("r5", 1);
  d.Step(0);
  d.OnTeammateLiveliness("r5", 0);
  EXPECT_FALSE(d.Step(50 * kMs).end);
  EXPECT_EQ(*d.Step(1050 * kMs).end, EndReason::kMissionDone);
}

// A companion that exited before this robot ever saw it: the survivor ends COMPANION_LOST after
// companion_timeout_s instead of standing until TIMED_OUT.
TEST(BehaviorDriver, ACompanionNeverSeenIsLostAfterTheTimeout) {
  std::vector<behavior::Inputs> seen;
  BehaviorNodeOptions o = Options();
  o.companion_timeout_s = 10.0;
  BehaviorDriver d(o, std::make_unique<Scripted>(std::vector<State>{State::kStart}, &seen));
  EXPECT_FALSE(d.Step(1000 * kMs).end);
  EXPECT_FALSE(d.Step(10950 * kMs).end);
  const DriverStep s = d.Step(11000 * kMs);
  ASSERT_TRUE(s.end);
  EXPECT_EQ(*s.end, EndReason::kCompanionLost);
}

// After a freeze with no fresh evidence the node presumes its companion lost: the next step ends.
TEST(BehaviorDriver, APresumedLostCompanionEndsTheRobot) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Options(), std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
  d.OnTeammateLiveliness("r5", 1);
  d.OnTeammateMessage("r5", Msg("WATCHING 1", 1));
  EXPECT_FALSE(d.Step(0).end);
  d.OnTeammatePresumedLost("r5");
  const DriverStep s = d.Step(50 * kMs);
  ASSERT_TRUE(s.end);
  EXPECT_EQ(*s.end, EndReason::kCompanionLost);
}

BehaviorNodeOptions Trio() {
  BehaviorNodeOptions o = Options();
  o.team = {"r5", "r6"};
  return o;
}

// A trio: r6 lost mid-mission is handed to the behavior once (Inputs::lost_teammates) and the
// robot goes on; r5 lost too leaves it alone: COMPANION_LOST. Messages come from each line.
TEST(BehaviorDriver, ATrioGoesOnWithOneTeammateLostAndStopsWhenAlone) {
  std::vector<behavior::Inputs> seen;
  BehaviorDriver d(Trio(), std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
  d.OnTeammateLiveliness("r5", 1);
  d.OnTeammateLiveliness("r6", 1);
  d.OnTeammateMessage("r5", Msg("WATCHING 1 r6", 1));
  d.OnTeammateMessage("r6", protocol::MakeMessage("r6", "DANGER", 0, 1));
  d.OnTeammateMessage("r7", Msg("MOVING 9", 1));  // not a teammate's line
  EXPECT_FALSE(d.Step(0).end);
  ASSERT_EQ(seen.back().inbox.size(), 2u);
  EXPECT_EQ(seen.back().inbox[1].text, "DANGER");
  d.OnTeammateLiveliness("r6", 0);
  EXPECT_FALSE(d.Step(50 * kMs).end);
  EXPECT_EQ(seen.back().lost_teammates, std::vector<std::string>{"r6"});
  EXPECT_FALSE(d.Step(100 * kMs).end);
  EXPECT_TRUE(seen.back().lost_teammates.empty());  // once
  d.OnTeammateLiveliness("r5", 0);
  const std::size_t ticks = seen.size();
  const DriverStep s = d.Step(150 * kMs);
  ASSERT_TRUE(s.end);
  EXPECT_EQ(*s.end, EndReason::kCompanionLost);
  // Alone: it ends before the controller ticks again, so no command from the old picture.
  EXPECT_EQ(seen.size(), ticks);
  EXPECT_FALSE(s.outputs);
}

// A trio where one teammate finished and the other was lost: not alone (the behavior finishes
// solo), and done once in END.
TEST(BehaviorDriver, ATrioWithOneFinishedAndOneLostFinishes) {
  std::vector<behavior::Inputs> seen;
  const std::vector<State> states{State::kWatch, State::kWatch, State::kEnd};
  BehaviorDriver d(Trio(), std::make_unique<Scripted>(states, &seen));
  d.OnTeammateLiveliness("r5", 1);
  d.OnTeammateLiveliness("r6", 1);
  d.OnTeammateMessage("r5", Msg("STOPPED 3 r6", 1));
  EXPECT_FALSE(d.Step(0).end);
  d.OnTeammateLiveliness("r6", 0);
  EXPECT_FALSE(d.Step(50 * kMs).end);
  EXPECT_FALSE(d.Step(100 * kMs).end);  // END
  EXPECT_FALSE(d.Step(1050 * kMs).end);
  const DriverStep s = d.Step(1100 * kMs);
  ASSERT_TRUE(s.end);
  EXPECT_EQ(*s.end, EndReason::kMissionDone);
}

TEST(BehaviorDriver, TimesOut) {
  std::vector<behavior::Inputs> seen;
  BehaviorNodeOptions o = Options();
  o.max_sim_time_s = 1.0;
  BehaviorDriver d(o, std::make_unique<Scripted>(std::vector<State>{State::kWatch}, &seen));
  EXPECT_FALSE(d.Step(999 * kMs).end);
  EXPECT_EQ(*d.Step(1000 * kMs).end, EndReason::kTimedOut);
}

TEST(BehaviorNodeOptions, RejectsBadFieldsByName) {
  BehaviorNodeOptions o = Options();
  o.behavior_hz = 0;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("behavior_hz"), std::string::npos);
  }
  // The team: 1 to 4 robot names, distinct, not the robot itself; the robot a robot name.
  for (const auto& [team, why] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{}, "1 to 4"},
           {{"r5", "r6", "r7", "r8", "r9"}, "1 to 4"},
           {{"r5", "r5"}, "'r5' named twice"},
           {{"r5", "r4"}, "'r4' is the robot itself"},
           {{"R5"}, "'R5' not a robot name"},
           {{"r5", ""}, "'' not a robot name"}}) {
    o = Options();
    o.team = team;
    try {
      o.Validate();
      ADD_FAILURE() << why;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("behavior team"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
  o = Options();
  o.team = {"r5", "r6", "r7", "r8"};
  EXPECT_NO_THROW(o.Validate());
  o.robot = "4r";
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  for (auto [field, value] : {std::pair<const char*, double>{"companion_timeout_s", 0.5},
                              {"companion_timeout_s", std::nan("")},
                              {"companion_silence_s", 1.0},
                              {"companion_silence_s", 1e9}}) {
    o = Options();
    (std::string(field) == "companion_timeout_s" ? o.companion_timeout_s : o.companion_silence_s) =
        value;
    try {
      o.Validate();
      ADD_FAILURE() << field << " " << value;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

TEST(MakeMissionController, BuildsTheProductBehavior) {
  auto controller =
      MakeMissionController(Options(), robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG));
  ASSERT_NE(controller, nullptr);
  behavior::Inputs in;
  const behavior::Outputs out = controller->Step(in);
  EXPECT_EQ(out.state, State::kStart);  // nothing sensed yet
}

}  // namespace
}  // namespace overwatch::nodes
