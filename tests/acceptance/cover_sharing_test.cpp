// Issue 12 §2 in process, on trio (three robots): robots share cover sightings on the mission's
// cover channel (the same delay, jitter and loss as the messages), and the mission still meets
// its invariants. With --share-cover off nothing is sent on it. Seed 1.
#include <gtest/gtest.h>

#include <string>

#include "mission_run.hpp"

namespace overwatch::testing {
namespace {

TEST(CoverSharing, TrioSharesSightingsAndStillMeetsTheInvariants) {
  const sim::Arena arena = sim::LoadTeamArena(std::string(OVERWATCH_ARENAS_DIR) + "/trio.yaml");
  mission::MissionOptions options = ProductOptions();
  for (const bool share : {true, false}) {
    options.share_cover = share;
    mission::ChannelCounts cover;
    const mission::MissionResult r = RunMission(
        arena, 1, [&](mission::MissionRunner& runner) {
          runner.SetProgress([&](const mission::Progress& p) {
            if (p.final) cover = runner.cover_channel().counts();
          });
        },
        options);
    const std::string why = Describe(r);
    EXPECT_TRUE(r.success) << why;
    EXPECT_EQ(r.max_movers, 1) << why;
    EXPECT_GT(r.bounds_total, 0) << why;
    if (share) {
      // Every robot scans or watches: sightings from all of them, each delivered to two teammates.
      EXPECT_GT(cover.sent, 10u) << why;
      EXPECT_EQ(cover.received + cover.dropped + cover.in_flight, 2 * cover.sent);
    } else {
      EXPECT_EQ(cover.sent, 0u);
    }
  }
}

}  // namespace
}  // namespace overwatch::testing
