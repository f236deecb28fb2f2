// Issue 3 section 5, lost messages: dropping any single inter-robot message still ends in
// success. A reference run publishes N messages; run k drops the k-th (counted over both robots'
// lines) for every k in 1..N. The k are split over kShards CTest cases so `ctest -j2` runs them
// on both cores. The arena is small so that N, and the suite's time, stay within the CI budget.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mission_run.hpp"

namespace overwatch::testing {
namespace {

constexpr int kShards = 8;

// One cover between the start and the beacon: START, a bound to cover, hand-offs, the end.
const char* const kSmallRoom = R"(
name: small_room
size: [9.0, 5.0]
endpoint: {at: [8.95, 2.5], facing_deg: 180, width: 0.6, squares: 4}
cover:
  - [[4.2, 1.5], [5.2, 1.5]]
robots:
  r4: [1.0, 2.0, 0]
  r5: [1.0, 3.2, 0]
)";

sim::Arena SmallRoom() { return sim::ParseArenaText(kSmallRoom, "small_room.yaml"); }

const mission::MissionResult& Reference() {
  static const mission::MissionResult reference = RunMission(SmallRoom(), 1);
  return reference;
}

TEST(LostMessages, ReferenceRunSucceeds) {
  EXPECT_TRUE(Reference().success) << Describe(Reference());
  EXPECT_GT(Reference().messages.sent, 0u);
}

class DropOne : public ::testing::TestWithParam<int> {};

TEST_P(DropOne, EverySingleLossStillSucceeds) {
  ASSERT_TRUE(Reference().success) << "reference run failed\n" << Describe(Reference());
  const sim::Arena arena = SmallRoom();
  const std::uint64_t n = Reference().messages.sent;
  std::vector<std::uint64_t> failed;
  std::string first_failure;
  for (std::uint64_t k = static_cast<std::uint64_t>(GetParam()) + 1; k <= n; k += kShards) {
    const auto r = RunMission(arena, 1, [k](mission::MissionRunner& runner) {
      runner.channel().DropNth(k);
    });
    if (r.success && r.both_moving_s == 0.0) continue;
    failed.push_back(k);
    if (first_failure.empty()) first_failure = Describe(r);
  }
  EXPECT_TRUE(failed.empty()) << failed.size() << " of the drops in this shard failed, first k="
                              << (failed.empty() ? 0 : failed.front()) << " of N=" << n << "\n"
                              << first_failure;
}

INSTANTIATE_TEST_SUITE_P(Shards, DropOne, ::testing::Range(0, kShards));

}  // namespace
}  // namespace overwatch::testing
