#include "overwatch/util/periodic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace overwatch::util {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(Periodic, FiresAtExactMultiplesOfItsPeriod) {
  Periodic p(20.0);
  EXPECT_EQ(p.period_ns(), 50 * kMs);
  EXPECT_TRUE(p.Due(0));
  p.Done(0);
  EXPECT_FALSE(p.Due(49 * kMs));
  EXPECT_TRUE(p.Due(50 * kMs));
  p.Done(60 * kMs);  // late: the next one stays on the grid
  EXPECT_EQ(p.next_ns(), 100 * kMs);
}

TEST(Periodic, TwoRatesInterleaveWithoutDrift) {
  // Physics 50 Hz and behavior 20 Hz driven the way the runner drives them: always jump to the
  // earliest next occurrence. After 1 s each has fired exactly rate times.
  Periodic physics(50.0);
  Periodic behavior(20.0);
  int physics_count = 0;
  int behavior_count = 0;
  for (std::int64_t t = 0; t < 1000 * kMs;
       t = std::min(physics.next_ns(), behavior.next_ns())) {
    if (physics.Due(t)) { ++physics_count; physics.Done(t); }
    if (behavior.Due(t)) { ++behavior_count; behavior.Done(t); }
  }
  EXPECT_EQ(physics_count, 50);
  EXPECT_EQ(behavior_count, 20);
}

}  // namespace
}  // namespace overwatch::util
