// Issue 3 section 5, danger: an intruder moving in the watcher's view produces DANGER, and the
// mover's speed rises within 1 s. "Rises" is checked two ways: against the mover's own speed
// earlier in that bound (the report's danger_responses), and against the same run with every
// DANGER message dropped, which is identical up to the DANGER, so the rise is the DANGER's doing.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "mission_run.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::testing {
namespace {

// No cover, so the first bound is one long leg to the beacon; the intruder paces to and fro
// beside the beacon, in the watcher's view from the start, clear of the robots' way.
const char* const kDangerRoom = R"(
name: danger_room
size: [12.0, 6.0]
endpoint: {at: [11.95, 3.0], facing_deg: 180, width: 0.6, squares: 4}
cover: []
robots:
  r4: [1.0, 2.4, 0]
  r5: [1.0, 3.6, 0]
intruders:
  - {path: [[9.6, 4.4], [9.6, 5.6]], speed: 0.5, radius: 0.25, start_s: 0, mode: pingpong}
)";

const char* const kQuietRoom = R"(
name: quiet_room
size: [12.0, 6.0]
endpoint: {at: [11.95, 3.0], facing_deg: 180, width: 0.6, squares: 4}
cover: []
robots:
  r4: [1.0, 2.4, 0]
  r5: [1.0, 3.6, 0]
)";

bool IsDanger(const protocol::RobotMessage& m) {
  return protocol::ParseMessage(m.text).type == protocol::MessageType::kDanger;
}

// The mover's commanded speed at the first behavior tick at or after t_s.
std::optional<double> CommandAt(const mission::MissionRunner& runner, const std::string& robot,
                                double t_s) {
  for (const auto& p : runner.metrics().robot(robot).track) {
    if (p.t_s >= t_s - 1e-9) return p.command_mps;
  }
  return std::nullopt;
}

class Danger : public ::testing::TestWithParam<int> {};

TEST_P(Danger, IntruderInViewMakesTheMoverSpeedUpWithinOneSecond) {
  const sim::Arena arena = sim::ParseArenaText(kDangerRoom, "danger_room.yaml");
  const auto seed = static_cast<std::uint64_t>(GetParam());
  mission::MissionOptions options = ProductOptions();
  options.max_sim_time_s = 120;
  mission::MissionRunner with(arena, options, seed);
  const mission::MissionResult r = with.Run();
  const std::string why = Describe(r);
  const mission::DangerResponse* first = nullptr;
  for (const auto& d : r.danger_responses) {
    if (!d.mover.empty()) {
      first = &d;
      break;
    }
  }
  ASSERT_NE(first, nullptr) << "no DANGER while a robot was bounding\n" << why;
  ASSERT_TRUE(first->command_rise_s) << "commanded speed never rose\n" << why;
  EXPECT_LE(*first->command_rise_s, 1.0) << why;
  ASSERT_TRUE(first->truth_rise_s) << "true speed never rose\n" << why;
  EXPECT_LE(*first->truth_rise_s, 1.0) << why;

  mission::MissionRunner without(arena, options, seed);
  without.channel().SetDropPredicate(
      [](std::uint64_t, const protocol::RobotMessage& m) { return IsDanger(m); });
  without.Run();
  bool faster = false;
  for (double t = first->sent_s; t <= first->sent_s + 1.0 && !faster; t += 0.05) {
    const auto a = CommandAt(with, first->mover, t);
    const auto b = CommandAt(without, first->mover, t);
    faster = a && b && *a > *b + 0.05;
  }
  EXPECT_TRUE(faster) << "the mover was no faster than without the DANGER\n" << why;
}

INSTANTIATE_TEST_SUITE_P(Seeds, Danger, ::testing::Values(1, 2, 3));

TEST(Danger, NoIntruderNoDanger) {
  const sim::Arena arena = sim::ParseArenaText(kQuietRoom, "quiet_room.yaml");
  const mission::MissionResult r = RunMission(arena, 1);
  EXPECT_EQ(r.danger_messages, 0) << "DANGER without an intruder: the companion or noise\n"
                                  << Describe(r);
  EXPECT_TRUE(r.success) << Describe(r);
}

}  // namespace
}  // namespace overwatch::testing
