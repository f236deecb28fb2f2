#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::protocol {
namespace {

RobotMessage From(const char* sender, std::uint32_t number) {
  return MakeMessage(sender, "MOVING 1", 0, number);
}

TEST(DuplicateFilter, AcceptsNewerAndRejectsRepeatedOrOlderNumbers) {
  DuplicateFilter filter;
  EXPECT_TRUE(filter.Accept(From("r4", 1)));
  EXPECT_FALSE(filter.Accept(From("r4", 1)));
  EXPECT_TRUE(filter.Accept(From("r4", 2)));
  EXPECT_TRUE(filter.Accept(From("r4", 7)));  // gaps are fine: delivery is not guaranteed
  EXPECT_FALSE(filter.Accept(From("r4", 5)));
  EXPECT_FALSE(filter.Accept(From("r4", 7)));
  EXPECT_TRUE(filter.Accept(From("r4", 8)));
}

TEST(DuplicateFilter, KeepsOneCounterPerSender) {
  DuplicateFilter filter;
  EXPECT_TRUE(filter.Accept(From("r4", 5)));
  EXPECT_TRUE(filter.Accept(From("r5", 5)));
  EXPECT_FALSE(filter.Accept(From("r5", 1)));
  EXPECT_FALSE(filter.Accept(From("r4", 5)));
  EXPECT_TRUE(filter.Accept(From("r5", 6)));
}

TEST(DuplicateFilter, AFarLowerNumberMeansTheSenderRestarted) {
  DuplicateFilter filter;
  ASSERT_TRUE(filter.Accept(From("r4", 5000)));
  EXPECT_TRUE(filter.Accept(From("r4", 1)));
  EXPECT_TRUE(filter.Accept(From("r4", 2)));
  EXPECT_FALSE(filter.Accept(From("r4", 2)));
}

TEST(DuplicateFilter, RestartGapBoundary) {
  const std::uint32_t gap = DuplicateFilter::kRestartGap;
  DuplicateFilter filter;
  ASSERT_TRUE(filter.Accept(From("r4", gap + 1)));
  EXPECT_FALSE(filter.Accept(From("r4", 1)));  // exactly kRestartGap below: a stale message
  ASSERT_TRUE(filter.Accept(From("r4", gap + 2)));
  EXPECT_TRUE(filter.Accept(From("r4", 1)));   // more than kRestartGap below: a restart
}

TEST(DuplicateFilter, CounterWrapAroundIsARestart) {
  DuplicateFilter filter;
  ASSERT_TRUE(filter.Accept(From("r4", std::numeric_limits<std::uint32_t>::max())));
  EXPECT_TRUE(filter.Accept(From("r4", 1)));
}

}  // namespace
}  // namespace overwatch::protocol
