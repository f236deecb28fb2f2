#include "overwatch/nodes/world/pacer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace overwatch::nodes::world {
namespace {

constexpr std::int64_t kPacerMs = 1000000;

// Runs every due step at wall_ns; returns how many ran.
int RunDue(Pacer& pacer, std::int64_t wall_ns) {
  int n = 0;
  while (pacer.StepDue(wall_ns)) {
    pacer.StepDone();
    ++n;
  }
  return n;
}

TEST(Pacer, RealTimeRunsOneStepPerStepOfWallTime) {
  Pacer pacer({1.0, 0.02, 0.2}, 0);
  EXPECT_EQ(RunDue(pacer, 19 * kPacerMs), 0);
  EXPECT_EQ(pacer.WaitNs(19 * kPacerMs), 1 * kPacerMs);
  EXPECT_EQ(RunDue(pacer, 20 * kPacerMs), 1);
  EXPECT_EQ(RunDue(pacer, 100 * kPacerMs), 4);
  EXPECT_DOUBLE_EQ(pacer.sim_time_s(), 0.1);
}

TEST(Pacer, FactorFiveRunsFiveTimesFaster) {
  Pacer pacer({5.0, 0.02, 0.2}, 0);
  int steps = 0;
  for (std::int64_t t = 1; t <= 100; ++t) steps += RunDue(pacer, t * kPacerMs);  // a 1 ms loop
  EXPECT_EQ(steps, 25);
  EXPECT_NEAR(pacer.sim_time_s(), 0.5, 1e-12);
  EXPECT_EQ(pacer.WaitNs(100 * kPacerMs), 4 * kPacerMs);
  EXPECT_EQ(pacer.lost_s(), 0);
}

TEST(Pacer, SmallBacklogIsCaughtUpWithoutLoss) {
  Pacer pacer({1.0, 0.02, 0.2}, 0);
  EXPECT_EQ(RunDue(pacer, 150 * kPacerMs), 7);  // 0.15 s behind < max lag
  EXPECT_EQ(pacer.lost_s(), 0);
}

TEST(Pacer, LargeBacklogIsDroppedNotBurst) {
  Pacer pacer({1.0, 0.02, 0.2}, 0);
  const int n = RunDue(pacer, 1000 * kPacerMs);  // a 1 s stall
  EXPECT_LT(n, 15);
  EXPECT_GT(pacer.lost_s(), 0.7);
  // After the stall the schedule is real time again from the stall's end.
  EXPECT_EQ(RunDue(pacer, 1020 * kPacerMs), 1);
}

TEST(PacerOptions, RejectsOutOfRangeFieldsByName) {
  try {
    PacerOptions{0.0, 0.02, 0.2}.Validate();
    FAIL() << "rtf 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rtf"), std::string::npos);
  }
  EXPECT_THROW((PacerOptions{1.0, 0.0, 0.2}.Validate()), std::invalid_argument);
  EXPECT_THROW((PacerOptions{1.0, 0.02, 0.01}.Validate()), std::invalid_argument);
  EXPECT_NO_THROW((PacerOptions{1.0, 0.02, 0.2}.Validate()));
}

}  // namespace
}  // namespace overwatch::nodes::world
