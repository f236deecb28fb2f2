#include "overwatch/report/deploy_report.hpp"

#include <gtest/gtest.h>

namespace overwatch::report {
namespace {

using behavior::State;
using nodes::report::EndReason;

sim::Arena Box() {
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

TruthRow Row(double t, const std::string& robot, double x, double y, double v) {
  return {t, robot, {{x, y, 0}, {v, 0}, x - 1.0, 0}};
}

// r4 drives east from t=1 to t=5 while r5 waits, then r5 drives from t=5 to t=9; both end
// near the beacon. The truth is sampled every 0.5 s.
DeployRun Leapfrog(const sim::Arena& arena) {
  DeployRun run;
  run.arena = &arena;
  run.seed = 4;
  run.wall_time_s = 12;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.5 * k;
    const double x4 = t <= 1 ? 1.0 : std::min(5.0, 1.0 + (t - 1));
    const double x5 = t <= 5 ? 1.0 : std::min(5.0, 1.0 + (t - 5));
    run.truth.push_back(Row(t, "r4", x4, 2.0, t > 1 && t <= 5 ? 1.0 : 0.0));
    run.truth.push_back(Row(t, "r5", x5, 2.4, t > 5 && t <= 9 ? 1.0 : 0.0));
  }
  BehaviorLog& r4 = run.behaviors["r4"];
  BehaviorLog& r5 = run.behaviors["r5"];
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.5 * k;
    r4.ticks.push_back({t, t < 1 ? State::kStart : t <= 5 ? State::kBoundForward : State::kEnd, {}});
    r5.ticks.push_back({t, t <= 5 ? State::kWatch : t <= 9 ? State::kBoundForward : State::kEnd, {}});
  }
  r4.sent.push_back({1.0, protocol::MakeMessage("r4", "MOVING 1", 1000000000, 1), std::nullopt});
  r4.sent.push_back({5.0, protocol::MakeMessage("r4", "STOPPED", 5000000000, 2), std::nullopt});
  r5.received = r4.sent;
  r4.end = EndReason::kMissionDone;
  r5.end = EndReason::kMissionDone;
  return run;
}

TEST(DeployReport, ALeapfrogRunSucceedsWithNoOverlap) {
  const sim::Arena arena = Box();
  const DeployRun run = Leapfrog(arena);
  const DeployOutcome out = Replay(run);
  const mission::MissionResult& r = out.result;
  EXPECT_TRUE(r.success) << (r.failures.empty() ? "" : r.failures[0].detail);
  EXPECT_DOUBLE_EQ(r.both_moving_s, 0.0);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 10.0);
  EXPECT_DOUBLE_EQ(r.wall_time_s, 12.0);
  ASSERT_EQ(r.robots.size(), 2u);
  EXPECT_EQ(r.robots[0].name, "r4");
  EXPECT_EQ(r.robots[0].final_state, State::kEnd);
  EXPECT_TRUE(r.robots[0].reached_endpoint);
  EXPECT_EQ(r.robots[0].bounds, 1);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_m, 4.0);
  EXPECT_EQ(r.messages.sent, 2u);
  EXPECT_EQ(r.messages.received, 2u);
  EXPECT_EQ(r.messages.dropped, 0u);
}

// As the behavior node writes them: its own publications carry no sender, receipts do, and
// both carry the host's monotonic clock.
TEST(DeployReport, MessagesGetDeliveryLatencyDuplicatesAndWallTimeFromTheLogs) {
  const sim::Arena arena = Box();
  DeployRun run = Leapfrog(arena);
  BehaviorLog& r4 = run.behaviors["r4"];
  BehaviorLog& r5 = run.behaviors["r5"];
  r4.sent.clear();
  r5.received.clear();
  for (std::uint32_t n = 1; n <= 4; ++n) {
    const double t = 1.0 + n;
    protocol::RobotMessage m = protocol::MakeMessage("", n == 1 ? "DANGER" : "MOVING 1", 0, n);
    r4.sent.push_back({t, m, std::int64_t{1'000'000'000} * n});
    m.sender = "r4";
    if (n == 3) continue;  // lost
    // Sim latency 0.2 s at every receipt; wall latency 50 ms.
    r5.received.push_back({t + 0.2, m, std::int64_t{1'000'000'000} * n + 50'000'000});
  }
  r5.received.push_back(r5.received.back());  // a duplicate
  const mission::MissionResult r = Replay(run).result;
  const mission::MessageSummary& m = r.message_stats;
  EXPECT_EQ(m.expected, 4u);
  EXPECT_EQ(m.delivered, 3u);
  ASSERT_TRUE(m.delivery_ratio);
  EXPECT_DOUBLE_EQ(*m.delivery_ratio, 0.75);
  EXPECT_EQ(m.duplicates, 1u);
  ASSERT_TRUE(m.latency_sim);
  EXPECT_EQ(m.latency_sim->count, 3u);
  EXPECT_NEAR(m.latency_sim->p50_ms, 200.0, 1e-6);
  EXPECT_NEAR(m.latency_sim->max_ms, 200.0, 1e-6);
  ASSERT_TRUE(m.latency_wall);
  EXPECT_NEAR(m.latency_wall->p95_ms, 50.0, 1e-9);
  // The DANGER is attributed to the robot whose log published it.
  ASSERT_EQ(r.danger_responses.size(), 1u);
  EXPECT_EQ(r.danger_responses[0].sender, "r4");
  // r5 starts its bound on the tick r4 ends its own: one hand-off, no wait.
  EXPECT_EQ(r.handoff_stalls, 0);
  ASSERT_TRUE(r.handoff_wait_max_s);
  EXPECT_DOUBLE_EQ(*r.handoff_wait_max_s, 0.0);
}

TEST(DeployReport, TicksBeforeTheFirstTruthSampleUseTheStartPose) {
  const sim::Arena arena = Box();
  DeployRun run = Leapfrog(arena);
  run.truth.erase(run.truth.begin(), run.truth.begin() + 2);  // truth starts at 0.5 s
  run.behaviors["r4"].ticks.insert(run.behaviors["r4"].ticks.begin(), {-0.1, State::kStart, {}});
  const DeployOutcome out = Replay(run);
  const auto& track = out.metrics->robot("r4").track;
  ASSERT_FALSE(track.empty());
  EXPECT_DOUBLE_EQ(track.front().pose.x_m, 1.0);  // not the origin
  EXPECT_DOUBLE_EQ(track.front().pose.y_m, 2.0);
}

TEST(DeployReport, OverlappingMotionIsCounted) {
  const sim::Arena arena = Box();
  DeployRun run = Leapfrog(arena);
  for (TruthRow& row : run.truth) {
    if (row.robot == "r5" && row.t_s > 3 && row.t_s <= 5) row.truth.velocity.linear_mps = 0.5;
  }
  const DeployOutcome out = Replay(run);
  EXPECT_DOUBLE_EQ(out.result.both_moving_s, 2.0);  // samples at 3.5 .. 5.0
  EXPECT_EQ(out.result.max_movers, 2);               // from the same ground truth
}

TEST(DeployReport, ASurvivorThatStoppedFailsAndSaysWhy) {
  const sim::Arena arena = Box();
  DeployRun run = Leapfrog(arena);
  BehaviorLog& r5 = run.behaviors["r5"];
  r5.ticks.resize(11);  // still in WATCH at t = 5 when r4 "died"
  r5.end = EndReason::kCompanionLost;
  r5.received.clear();
  const DeployOutcome out = Replay(run);
  EXPECT_FALSE(out.result.success);
  ASSERT_FALSE(out.result.failures.empty());
  EXPECT_NE(out.result.failures[0].detail.find("COMPANION_LOST"), std::string::npos)
      << out.result.failures[0].detail;
  EXPECT_EQ(out.result.messages.dropped, 2u);
  const auto json = DeployReportJson(run, out, {{"r4", "fastdds"}, {"r5", "cyclonedds"}},
                                     {{"world", {{"lost_s", 0}}}});
  EXPECT_EQ(json["deployment"]["behavior_end"]["r5"], "COMPANION_LOST");
  EXPECT_EQ(json["deployment"]["vendors"]["r5"], "cyclonedds");
  EXPECT_EQ(json["deployment"]["world"]["lost_s"], 0);
  for (const char* key : {"arena", "seed", "success", "sim_time_s", "wall_time_s", "robots",
                          "both_moving_s", "max_movers", "bounds_in_cover", "bounds_total",
                          "danger_events", "messages"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_TRUE(json["robots"]["r4"].contains("final_state"));
}

TEST(DeployReport, CollisionsBecomeEventsAndAFailure) {
  const sim::Arena arena = Box();
  DeployRun run = Leapfrog(arena);
  for (TruthRow& row : run.truth) {
    if (row.robot == "r4" && row.t_s >= 3.0) row.truth.collisions = 1;
  }
  const DeployOutcome out = Replay(run);
  EXPECT_FALSE(out.result.success);
  ASSERT_EQ(out.result.collisions.size(), 1u);
  EXPECT_EQ(out.result.collisions[0].robot, "r4");
  EXPECT_DOUBLE_EQ(out.result.collisions[0].t_s, 3.0);
  EXPECT_EQ(out.result.behavior_steps, 42u);
}

TEST(DeployReport, RobotsNotInTheArenaAreRejected) {
  const sim::Arena arena = Box();
  DeployRun run = Leapfrog(arena);
  run.behaviors["r9"] = {};
  EXPECT_THROW(Replay(run), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::report
