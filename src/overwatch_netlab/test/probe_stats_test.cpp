// The probe sink's summary: loss, duplicates, reordering, delay quantiles, throughput.
#include <gtest/gtest.h>

#include "overwatch/netlab/probe_stats.hpp"

namespace overwatch::netlab {
namespace {

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  EXPECT_EQ(Quantile({}, 0.5), 0);
  EXPECT_EQ(Quantile({3, 1, 2}, 0.5), 2);
  EXPECT_EQ(Quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_EQ(Quantile({1, 2, 3, 4}, 0), 1);
  EXPECT_EQ(Quantile({1, 2, 3, 4}, 1), 4);
}

TEST(ProbeStats, CountsLossDuplicatesAndReordering) {
  ProbeStats s;
  const std::int64_t ms = 1000000;
  s.Add(0, 10 * ms, 100, 0);
  s.Add(2, 12 * ms, 100, 1 * ms);
  s.Add(1, 11 * ms, 100, 2 * ms);  // after 2: reordered
  s.Add(2, 12 * ms, 100, 3 * ms);  // again: duplicate
  const ProbeSummary r = s.Summarize(5);
  EXPECT_EQ(r.received, 3);
  EXPECT_EQ(r.duplicates, 1);
  EXPECT_EQ(r.reordered, 1);
  EXPECT_DOUBLE_EQ(r.loss, 0.4);
  EXPECT_DOUBLE_EQ(r.delay_median_ms, 11);
  EXPECT_DOUBLE_EQ(r.delay_min_ms, 10);
  EXPECT_DOUBLE_EQ(r.delay_max_ms, 12);
  // 3 packets after the first, 142 wire bytes each, over 3 ms.
  EXPECT_NEAR(r.throughput_kbit, 3 * 142 * 8 / 3e-3 / 1000, 1e-6);
  EXPECT_EQ(r.ToJson().at("delay_ms").at("median"), 11);
}

}  // namespace
}  // namespace overwatch::netlab
