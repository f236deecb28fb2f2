#include "overwatch/mission/handoff_waits.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace overwatch::mission {
namespace {

using behavior::State;

Transition T(double t, const std::string& robot, State from, State to) {
  return Transition{t, robot, from, to, {}};
}

TEST(HandoffWaits, TwoRobotsWaitFromArrivalToTheNextBound) {
  const std::vector<Transition> tr{
      T(0.0, "a", State::kStart, State::kBoundForward), T(0.0, "b", State::kStart, State::kWatch),
      T(10.0, "a", State::kBoundForward, State::kWatch),   // a arrives: b's turn
      T(12.5, "b", State::kWatch, State::kBoundForward),   // 2.5 s later
      T(30.0, "b", State::kBoundForward, State::kWatch),
      T(55.0, "a", State::kWatch, State::kBoundForward),   // 25 s later: a stall
      T(70.0, "a", State::kBoundForward, State::kEnd),
      T(71.0, "b", State::kWatch, State::kBoundForward),
      T(80.0, "b", State::kBoundForward, State::kEnd)};
  const auto waits = HandoffWaits(tr, 90.0);
  ASSERT_EQ(waits.size(), 3u);
  EXPECT_DOUBLE_EQ(waits[0], 2.5);
  EXPECT_DOUBLE_EQ(waits[1], 25.0);
  EXPECT_DOUBLE_EQ(waits[2], 1.0);
}

TEST(HandoffWaits, AWaitStillOpenAtTheEndLastsUntilThen) {
  const std::vector<Transition> tr{
      T(0.0, "a", State::kStart, State::kBoundForward), T(0.0, "b", State::kStart, State::kWatch),
      T(10.0, "a", State::kBoundForward, State::kWatch)};
  const auto waits = HandoffWaits(tr, 100.0);
  ASSERT_EQ(waits.size(), 1u);
  EXPECT_DOUBLE_EQ(waits[0], 90.0);
}

TEST(HandoffWaits, ALastArrivalWithNobodyWatchingIsNoWait) {
  const std::vector<Transition> tr{
      T(0.0, "a", State::kStart, State::kWatch), T(0.0, "b", State::kStart, State::kEnd),
      T(1.0, "a", State::kWatch, State::kBoundForward),
      T(9.0, "a", State::kBoundForward, State::kEnd)};
  EXPECT_TRUE(HandoffWaits(tr, 50.0).empty());
}

TEST(HandoffWaits, WithThreeRobotsTheTeamWaitsOnceForWhoeverMovesNext) {
  const std::vector<Transition> tr{
      T(0.0, "a", State::kStart, State::kBoundForward), T(0.0, "b", State::kStart, State::kWatch),
      T(0.0, "c", State::kStart, State::kWatch),
      T(10.0, "a", State::kBoundForward, State::kWatch),
      T(14.0, "c", State::kWatch, State::kBoundForward)};
  const auto waits = HandoffWaits(tr, 20.0);
  ASSERT_EQ(waits.size(), 1u);
  EXPECT_DOUBLE_EQ(waits[0], 4.0);
}

// Over DDS both robots tick on the shared clock: the watcher may start its bound in the same tick
// the mover reports its arrival, and the two transitions then carry the same time in either
// order. Either way the team did not wait (lab, Fast DDS, seed 2 of the full grid reported 14.4 s:
// from that arrival to the next bound's start, the whole of the other robot's bound).
TEST(HandoffWaits, ANextBoundStampedWithTheArrivalsTickIsNoWaitInEitherOrder) {
  for (const bool entry_first : {true, false}) {
    const Transition arrive = T(59.65, "b", State::kBoundForward, State::kWatch);
    const Transition leave = T(59.65, "a", State::kWatch, State::kBoundForward);
    std::vector<Transition> tr{T(0.0, "a", State::kStart, State::kWatch),
                               T(0.0, "b", State::kStart, State::kBoundForward)};
    tr.push_back(entry_first ? leave : arrive);
    tr.push_back(entry_first ? arrive : leave);
    tr.push_back(T(74.0, "a", State::kBoundForward, State::kEnd));
    tr.push_back(T(74.05, "b", State::kWatch, State::kBoundForward));
    tr.push_back(T(95.0, "b", State::kBoundForward, State::kEnd));
    const auto waits = HandoffWaits(tr, 100.0);
    ASSERT_FALSE(waits.empty()) << entry_first;
    EXPECT_LT(*std::max_element(waits.begin(), waits.end()), 0.1) << entry_first;
  }
}

}  // namespace
}  // namespace overwatch::mission
