// The nodes' wait set: notified from another thread, a readable descriptor, a deadline.
#include "overwatch/nodes/util/wake_set.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace overwatch::nodes {
namespace {

using std::chrono::milliseconds;
using WakeClock = std::chrono::steady_clock;

TEST(WakeSet, ANotificationFromAnotherThreadEndsTheWaitAndIsClearedByIt) {
  WakeSet wake;
  // Before or while the waiter sleeps: either way the wait ends at once.
  std::thread notifier([&wake] { wake.Notify(); });
  const auto start = WakeClock::now();
  EXPECT_FALSE(wake.Wait(std::chrono::seconds(10)));
  EXPECT_LT(WakeClock::now() - start, std::chrono::seconds(5));  // woken, not timed out
  notifier.join();
  // Seen and cleared: the next wait runs to its deadline.
  const auto again = WakeClock::now();
  EXPECT_FALSE(wake.Wait(milliseconds(30)));
  EXPECT_GE(WakeClock::now() - again, milliseconds(30));
}

TEST(WakeSet, ANotificationBeforeTheWaitIsNotLost) {
  WakeSet wake;
  wake.Notify();
  wake.Notify();
  const auto start = WakeClock::now();
  EXPECT_FALSE(wake.Wait(std::chrono::seconds(10)));
  EXPECT_LT(WakeClock::now() - start, std::chrono::seconds(5));
}

TEST(WakeSet, AReadableDescriptorEndsTheWaitAndIsReportedNotRead) {
  WakeSet wake;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  EXPECT_FALSE(wake.Wait(milliseconds(0), fds[0]));  // nothing yet
  ASSERT_EQ(write(fds[1], "x", 1), 1);
  EXPECT_TRUE(wake.Wait(std::chrono::seconds(10), fds[0]));
  EXPECT_TRUE(wake.Wait(milliseconds(0), fds[0]));  // still readable: not read
  close(fds[0]);
  close(fds[1]);
}

TEST(WakeSet, WaitsItsTimeoutRoundedUpNeverLess) {
  WakeSet wake;
  const auto start = WakeClock::now();
  EXPECT_FALSE(wake.Wait(std::chrono::microseconds(2500)));
  EXPECT_GE(WakeClock::now() - start, std::chrono::microseconds(2500));
}

}  // namespace
}  // namespace overwatch::nodes
