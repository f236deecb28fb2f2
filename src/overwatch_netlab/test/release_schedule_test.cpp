// The delayer's release times: delay, seeded jitter, and packet order under jitter.
#include <gtest/gtest.h>

#include <algorithm>

#include "overwatch/netlab/release_schedule.hpp"

namespace overwatch::netlab {
namespace {

constexpr std::int64_t kMs = 1000000;

TEST(ReleaseSchedule, FixedDelayWithoutJitter) {
  ReleaseSchedule s(20 * kMs, 0, Order::kKeep, 1);
  EXPECT_EQ(s.Next(0), 20 * kMs);
  EXPECT_EQ(s.Next(5 * kMs), 25 * kMs);
}

std::vector<std::int64_t> Delays(Order order, std::uint64_t seed, std::int64_t gap, int n) {
  ReleaseSchedule s(50 * kMs, 20 * kMs, order, seed);
  std::vector<std::int64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(s.Next(i * gap) - i * gap);
  return out;
}

TEST(ReleaseSchedule, JitterIsUniformWithinTheSpanAndSymmetric) {
  const auto d = Delays(Order::kReorder, 3, 100 * kMs, 20000);
  EXPECT_GE(*std::min_element(d.begin(), d.end()), 30 * kMs);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), 70 * kMs);
  std::vector<std::int64_t> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NEAR(static_cast<double>(sorted[sorted.size() / 2]), 50.0 * kMs, 0.5 * kMs);
  EXPECT_NEAR(static_cast<double>(sorted[sorted.size() / 10]), 34.0 * kMs, 0.5 * kMs);  // uniform
}

TEST(ReleaseSchedule, SameSeedSameDrawsOtherSeedOthers) {
  EXPECT_EQ(Delays(Order::kReorder, 9, kMs, 100), Delays(Order::kReorder, 9, kMs, 100));
  EXPECT_NE(Delays(Order::kReorder, 9, kMs, 100), Delays(Order::kReorder, 10, kMs, 100));
}

TEST(ReleaseSchedule, KeepOrderNeverOvertakesReorderDoes) {
  ReleaseSchedule keep(50 * kMs, 20 * kMs, Order::kKeep, 5);
  ReleaseSchedule reorder(50 * kMs, 20 * kMs, Order::kReorder, 5);
  std::int64_t last_keep = 0, last_reorder = 0;
  int overtaken = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t k = keep.Next(i * kMs), r = reorder.Next(i * kMs);
    EXPECT_GE(k, last_keep);
    EXPECT_GE(k, i * kMs + 30 * kMs);  // never less than the smallest delay
    if (r < last_reorder) ++overtaken;
    last_keep = k;
    last_reorder = std::max(last_reorder, r);
  }
  EXPECT_GT(overtaken, 100);  // 1 ms apart with a 40 ms span: reordering is common
}

TEST(HeldPackets, ReleasesDueIdsEarliestFirstTiesInHoldOrder) {
  HeldPackets h;
  h.Hold(7, 30);
  h.Hold(8, 10);
  h.Hold(9, 10);
  EXPECT_EQ(h.next_release_ns(), 10);
  EXPECT_TRUE(h.TakeDue(9).empty());
  EXPECT_EQ(h.TakeDue(10), (std::vector<std::uint32_t>{8, 9}));
  EXPECT_EQ(h.size(), 1u);
  EXPECT_EQ(h.TakeDue(100), (std::vector<std::uint32_t>{7}));
  EXPECT_TRUE(h.empty());
}

}  // namespace
}  // namespace overwatch::netlab
