// ResumeGuard: when a behavior node that was not running may tick again (DDS-free).
#include <gtest/gtest.h>

#include "overwatch/nodes/behavior/resume_guard.hpp"

namespace overwatch::nodes {
namespace {

constexpr std::int64_t kGuardMs = 1000000;

ResumeGuardOptions Guard() {
  ResumeGuardOptions o;
  o.settle_ns = 500 * kGuardMs;
  o.deadline_ns = 3000 * kGuardMs;
  return o;
}

const std::vector<std::string> kPair{"r5"};

// The pair's one teammate, r5, in this status.
TeamStatus R5(CompanionStatus s) { return {{"r5", s}}; }

// Resumed at wall 10 s, sim 20 s at rtf 2 (the freeze began at sim 14). The clock samples and
// companion messages DDS queued during the freeze arrive first; they are no evidence. Only a
// message stamped at or after the newest clock stamp taken by the first clock sample at least
// `settle` after the resume is.
TEST(ResumeGuard, HoldsUntilAMessageStampedAfterTheResume) {
  ResumeGuard g(Guard(), kPair);
  EXPECT_EQ(g.Poll(0, R5(CompanionStatus::kAlive)), ResumeVerdict::kNotHolding);
  g.OnMessage("r5", 30000 * kGuardMs);  // before any hold: forgotten
  g.Start(10000 * kGuardMs);
  g.OnClock(14100 * kGuardMs, 10001 * kGuardMs);   // the queued backlog
  g.OnMessage("r5", 15000 * kGuardMs);     // sent during the freeze by a companion since gone
  EXPECT_EQ(g.Poll(10002 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
  g.OnClock(20000 * kGuardMs, 10010 * kGuardMs);   // live again
  g.OnClock(20900 * kGuardMs, 10450 * kGuardMs);
  EXPECT_FALSE(g.threshold_ns());
  EXPECT_EQ(g.Poll(10460 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
  g.OnClock(21000 * kGuardMs, 10500 * kGuardMs);   // settle reached: the threshold is fixed
  ASSERT_TRUE(g.threshold_ns());
  EXPECT_EQ(*g.threshold_ns(), 21000 * kGuardMs);
  g.OnClock(21200 * kGuardMs, 10600 * kGuardMs);
  EXPECT_EQ(*g.threshold_ns(), 21000 * kGuardMs);
  EXPECT_EQ(g.Poll(10600 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
  g.OnMessage("r5", 20950 * kGuardMs);     // sent before the threshold: not enough
  EXPECT_EQ(g.Poll(10610 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
  g.OnMessage("r5", 21000 * kGuardMs);
  EXPECT_EQ(g.Poll(10700 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kResume);
  EXPECT_FALSE(g.holding());
  EXPECT_EQ(g.last_hold_ns(), 700 * kGuardMs);
  EXPECT_EQ(g.Poll(10800 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kNotHolding);
}

// A stale message with a stamp newer than the threshold-to-be, taken before the threshold is
// fixed, is compared with the fixed threshold; a companion reported lost or finished ends the
// hold at once; with no evidence the deadline presumes it lost.
TEST(ResumeGuard, LossOrFinishEndsTheHoldAndTheDeadlinePresumesLoss) {
  ResumeGuard g(Guard(), kPair);
  g.Start(0);
  g.OnClock(5000 * kGuardMs, 1 * kGuardMs);
  g.OnMessage("r5", 5500 * kGuardMs);
  g.OnClock(7000 * kGuardMs, 600 * kGuardMs);  // fixed at 7 s
  EXPECT_EQ(g.Poll(600 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
  EXPECT_EQ(g.Poll(700 * kGuardMs, R5(CompanionStatus::kLost)), ResumeVerdict::kResume);

  g.Start(10000 * kGuardMs);
  EXPECT_EQ(g.Poll(10100 * kGuardMs, R5(CompanionStatus::kFinished)), ResumeVerdict::kResume);

  g.Start(20000 * kGuardMs);  // no clock at all: nothing fixes the threshold
  g.OnMessage("r5", 99999 * kGuardMs);
  EXPECT_EQ(g.Poll(22999 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
  EXPECT_EQ(g.Poll(23000 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kPresumeLost);
  EXPECT_EQ(g.last_hold_ns(), 3000 * kGuardMs);

  g.Start(30000 * kGuardMs);  // a second hold forgets the first one's evidence
  g.OnClock(1000 * kGuardMs, 30600 * kGuardMs);
  EXPECT_EQ(g.Poll(30600 * kGuardMs, R5(CompanionStatus::kAlive)), ResumeVerdict::kHold);
}

// With no companion the clock after `settle` is all the evidence needed.
TEST(ResumeGuard, WithoutACompanionTheLiveClockEndsTheHold) {
  ResumeGuard g(Guard(), {});
  g.Start(0);
  g.OnClock(100 * kGuardMs, 100 * kGuardMs);
  EXPECT_EQ(g.Poll(100 * kGuardMs, TeamStatus{}), ResumeVerdict::kHold);
  g.OnClock(200 * kGuardMs, 500 * kGuardMs);
  EXPECT_EQ(g.Poll(500 * kGuardMs, TeamStatus{}), ResumeVerdict::kResume);
}

// A trio (r4 holding, teammates r5 and r6): the hold lasts until there is fresh evidence about
// EVERY live teammate; a fresh message from one is not enough, a teammate reported lost or
// finished needs none; at the deadline only the teammates without fresh evidence are presumed
// lost.
TEST(ResumeGuard, ATeamNeedsFreshEvidenceAboutEveryTeammate) {
  const std::vector<std::string> trio{"r5", "r6"};
  const TeamStatus alive{{"r5", CompanionStatus::kAlive}, {"r6", CompanionStatus::kAlive}};
  ResumeGuard g(Guard(), trio);
  g.Start(0);
  g.OnClock(9000 * kGuardMs, 600 * kGuardMs);  // threshold fixed at 9 s
  g.OnMessage("r5", 9100 * kGuardMs);
  g.OnMessage("r7", 9100 * kGuardMs);     // not a teammate: no evidence about anyone
  EXPECT_EQ(g.Poll(700 * kGuardMs, alive), ResumeVerdict::kHold);  // nothing fresh from r6
  g.OnMessage("r6", 8900 * kGuardMs);     // r6's, but sent before the threshold
  EXPECT_EQ(g.Poll(800 * kGuardMs, alive), ResumeVerdict::kHold);
  g.OnMessage("r6", 9050 * kGuardMs);
  EXPECT_EQ(g.Poll(900 * kGuardMs, alive), ResumeVerdict::kResume);
  EXPECT_TRUE(g.presumed_lost().empty());

  // r6 reported lost meanwhile: fresh word from r5 alone ends the hold.
  g.Start(10000 * kGuardMs);
  g.OnClock(20000 * kGuardMs, 10600 * kGuardMs);
  g.OnMessage("r5", 20000 * kGuardMs);
  EXPECT_EQ(g.Poll(10600 * kGuardMs, {{"r5", CompanionStatus::kAlive}, {"r6", CompanionStatus::kLost}}),
            ResumeVerdict::kResume);

  // Every teammate lost or finished: the hold ends at once, threshold or not.
  g.Start(20000 * kGuardMs);
  EXPECT_EQ(g.Poll(20001 * kGuardMs,
                   {{"r5", CompanionStatus::kFinished}, {"r6", CompanionStatus::kLost}}),
            ResumeVerdict::kResume);
  // ... but one of them finished and the other silent: hold, then presume only the silent one.
  g.Start(30000 * kGuardMs);
  g.OnClock(40000 * kGuardMs, 30600 * kGuardMs);
  const TeamStatus r5_done{{"r5", CompanionStatus::kFinished}, {"r6", CompanionStatus::kAlive}};
  EXPECT_EQ(g.Poll(32999 * kGuardMs, r5_done), ResumeVerdict::kHold);
  EXPECT_EQ(g.Poll(33000 * kGuardMs, r5_done), ResumeVerdict::kPresumeLost);
  EXPECT_EQ(g.presumed_lost(), std::vector<std::string>{"r6"});

  // Deadline with r5 fresh and r6 silent: r6 alone is presumed lost.
  g.Start(40000 * kGuardMs);
  g.OnClock(50000 * kGuardMs, 40600 * kGuardMs);
  g.OnMessage("r5", 50000 * kGuardMs);
  EXPECT_EQ(g.Poll(42000 * kGuardMs, alive), ResumeVerdict::kHold);
  EXPECT_EQ(g.Poll(43000 * kGuardMs, alive), ResumeVerdict::kPresumeLost);
  EXPECT_EQ(g.presumed_lost(), std::vector<std::string>{"r6"});
  EXPECT_FALSE(g.holding());
  g.Start(50000 * kGuardMs);
  EXPECT_TRUE(g.presumed_lost().empty());  // a new hold forgets the last verdict
}

}  // namespace
}  // namespace overwatch::nodes
