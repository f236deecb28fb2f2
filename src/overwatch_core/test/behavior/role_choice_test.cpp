#include "overwatch/core/behavior/role_choice.hpp"

#include <gtest/gtest.h>

namespace overwatch::behavior {
namespace {

TEST(RoleChoice, FartherRobotBoundsFirst) {
  EXPECT_EQ(ChooseStartRole("r4", 9.0, "r5", 7.0, 0.5), StartRole::kBound);
  EXPECT_EQ(ChooseStartRole("r5", 7.0, "r4", 9.0, 0.5), StartRole::kWatch);
  // Names do not matter when the ranges differ.
  EXPECT_EQ(ChooseStartRole("r5", 9.0, "r4", 7.0, 0.5), StartRole::kBound);
}

TEST(RoleChoice, TieWithinToleranceGoesToTheNameThatSortsFirst) {
  EXPECT_EQ(ChooseStartRole("r4", 8.0, "r5", 8.4, 0.5), StartRole::kBound);
  EXPECT_EQ(ChooseStartRole("r5", 8.4, "r4", 8.0, 0.5), StartRole::kWatch);
}

TEST(RoleChoice, BothSidesAlwaysDisagree) {
  for (double a = 5.0; a <= 7.0; a += 0.05) {
    for (double b = 5.0; b <= 7.0; b += 0.05) {
      const StartRole one = ChooseStartRole("r4", a, "r5", b, 0.5);
      const StartRole other = ChooseStartRole("r5", b, "r4", a, 0.5);
      EXPECT_NE(one, other) << a << " vs " << b;
    }
  }
}

TEST(RoleChoice, UnknownRangeCountsAsFarthest) {
  EXPECT_EQ(ChooseStartRole("r5", std::nullopt, "r4", 3.0, 0.5), StartRole::kBound);
  EXPECT_EQ(ChooseStartRole("r4", 3.0, "r5", std::nullopt, 0.5), StartRole::kWatch);
  EXPECT_EQ(ChooseStartRole("r4", std::nullopt, "r5", std::nullopt, 0.5), StartRole::kBound);
  EXPECT_EQ(ChooseStartRole("r5", std::nullopt, "r4", std::nullopt, 0.5), StartRole::kWatch);
}

TEST(RoleChoice, ToString) {
  EXPECT_EQ(to_string(StartRole::kBound), "BOUND");
  EXPECT_EQ(to_string(StartRole::kWatch), "WATCH");
}

}  // namespace
}  // namespace overwatch::behavior
