#include "overwatch/mission/message_stats.hpp"

#include <gtest/gtest.h>

namespace overwatch::mission {
namespace {

protocol::RobotMessage StatsMsg(const std::string& sender, std::uint32_t n) {
  return protocol::MakeMessage(sender, "MOVING 1", 0, n);
}

TEST(SummarizeLatencies, InterpolatesLinearlyAndIsEmptyForNoValues) {
  EXPECT_FALSE(SummarizeLatencies({}));
  const auto s = SummarizeLatencies({40, 10, 30, 20});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->count, 4u);
  EXPECT_DOUBLE_EQ(s->p50_ms, 25.0);
  EXPECT_DOUBLE_EQ(s->p95_ms, 38.5);
  EXPECT_DOUBLE_EQ(s->max_ms, 40.0);
}

TEST(MessageStats, CountsEachPairOnceAndOnlyWhileTheReceiverStillStepped) {
  MessageStats stats({"a", "b", "c"});
  for (const char* r : {"a", "b", "c"}) stats.OnTick(0.0, r);
  stats.OnPublish(1.0, StatsMsg("a", 1));
  stats.OnReceive(1.5, "b", StatsMsg("a", 1));
  stats.OnReceive(1.6, "b", StatsMsg("a", 1));  // duplicate
  stats.OnReceive(2.0, "c", StatsMsg("a", 1));
  stats.OnPublish(3.0, StatsMsg("a", 2));       // lost for b, c stopped before it
  stats.OnTick(4.0, "b");
  stats.OnTick(2.5, "c");
  stats.OnTick(4.0, "a");
  stats.OnReceive(2.0, "b", StatsMsg("x", 1));  // outside the team: counts nowhere
  stats.OnReceive(2.0, "b", StatsMsg("b", 1));  // its own: counts nowhere
  const MessageSummary s = stats.Summary();
  EXPECT_EQ(s.expected, 3u);  // (1 -> b), (1 -> c), (2 -> b)
  EXPECT_EQ(s.delivered, 2u);
  ASSERT_TRUE(s.delivery_ratio);
  EXPECT_DOUBLE_EQ(*s.delivery_ratio, 2.0 / 3.0);
  EXPECT_EQ(s.duplicates, 1u);
  ASSERT_TRUE(s.latency_sim);
  EXPECT_EQ(s.latency_sim->count, 2u);
  EXPECT_DOUBLE_EQ(s.latency_sim->max_ms, 1000.0);
  EXPECT_FALSE(s.latency_wall);  // nobody stamped wall time
}

TEST(MessageStats, WallLatencyNeedsBothEndsStamped) {
  MessageStats stats({"a", "b"});
  stats.OnTick(9.0, "b");
  stats.OnPublish(1.0, StatsMsg("a", 1), 1'000'000'000);
  stats.OnPublish(2.0, StatsMsg("a", 2));
  stats.OnReceive(1.1, "b", StatsMsg("a", 1), 1'030'000'000);
  stats.OnReceive(2.1, "b", StatsMsg("a", 2), 2'000'000'000);
  const MessageSummary s = stats.Summary();
  ASSERT_TRUE(s.latency_wall);
  EXPECT_EQ(s.latency_wall->count, 1u);
  EXPECT_DOUBLE_EQ(s.latency_wall->max_ms, 30.0);
  EXPECT_EQ(s.latency_sim->count, 2u);
}

TEST(MessageStats, NothingExpectedGivesNoRatio) {
  MessageStats stats({"a", "b"});
  stats.OnPublish(1.0, StatsMsg("a", 1));  // b never stepped
  EXPECT_FALSE(stats.Summary().delivery_ratio);
}

}  // namespace
}  // namespace overwatch::mission
