// The N-robot coordinator: order, hand-offs, loss of a teammate, and a seeded search over message
// schedules (loss, duplication, reordering, stale re-delivery) for a state with two movers.
#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "overwatch/core/behavior/coordinator.hpp"
#include "overwatch/core/behavior/role_choice.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::behavior {
namespace {

using protocol::MessageType;

std::vector<std::string> Others(const std::vector<std::string>& team, const std::string& self) {
  std::vector<std::string> out;
  for (const auto& n : team) {
    if (n != self) out.push_back(n);
  }
  return out;
}

// Feeds one protocol text from `from` into c, as the behavior does.
void Deliver(Coordinator& c, const std::string& from, const std::string& text, std::int64_t stamp) {
  const protocol::ParsedMessage p = protocol::ParseMessage(text);
  const int turn = p.argument ? static_cast<int>(*p.argument) : 0;
  switch (p.type) {
    case MessageType::kReady:
      c.OnReady(from, p.argument);
      break;
    case MessageType::kWatching:
      c.OnWatching(from, turn, p.next, stamp);
      break;
    case MessageType::kMoving:
      c.OnMoving(from, turn);
      break;
    case MessageType::kStopped:
      c.OnStopped(from, p.next ? std::optional<int>(turn) : std::nullopt, p.next);
      break;
    default:
      break;
  }
}

bool Moving(Role r) { return r == Role::kMover || r == Role::kSolo; }

TEST(Farthest, LargestRangeWinsTiesGoToTheFirstName) {
  EXPECT_EQ(Farthest({{"r4", 5.0}, {"r5", 9.0}, {"r6", 7.0}}, 0.5), "r5");
  EXPECT_EQ(Farthest({{"r6", 9.0}, {"r5", 8.7}, {"r4", 7.0}}, 0.5), "r5");
  EXPECT_EQ(Farthest({{"r6", std::nullopt}, {"r5", 80.0}}, 0.5), "r6");
  EXPECT_EQ(Farthest({{"b", std::nullopt}, {"a", std::nullopt}, {"c", 1.0}}, 0.5), "a");
}

TEST(Farthest, AgreesWithThePairRule) {
  for (double a = 5.0; a <= 7.0; a += 0.05) {
    for (double b = 5.0; b <= 7.0; b += 0.05) {
      const bool r4_bounds = ChooseStartRole("r4", a, "r5", b, 0.5) == StartRole::kBound;
      EXPECT_EQ(Farthest({{"r4", a}, {"r5", b}}, 0.5) == "r4", r4_bounds) << a << " " << b;
    }
  }
}

TEST(TeamCoordinator, StartWaitsForEveryReadyThenTheFarthestBounds) {
  const std::vector<std::string> team = {"r4", "r5", "r6"};
  const std::map<std::string, double> range = {{"r4", 6.0}, {"r5", 9.0}, {"r6", 7.5}};
  std::map<std::string, Coordinator> c;
  for (const auto& n : team) c.emplace(n, Coordinator(n, Others(team, n), 0.5));
  for (auto& [n, k] : c) k.SetOwnStartRange(range.at(n));
  c.at("r4").OnReady("r5", 9.0);
  EXPECT_EQ(c.at("r4").role(), Role::kUndecided);  // r6 not heard yet
  c.at("r4").OnReady("r6", 7.5);
  EXPECT_EQ(c.at("r4").role(), Role::kWatcher);
  EXPECT_EQ(c.at("r4").StandingText(), "WATCHING 0 r5");
  c.at("r5").OnReady("r4", 6.0);
  c.at("r5").OnReady("r6", 7.5);
  EXPECT_EQ(c.at("r5").role(), Role::kMover);
  EXPECT_EQ(c.at("r5").StandingText(), "MOVING 0");
  // r6 never heard r4's READY: r4's WATCHING naming r5 settles it as a watcher.
  Deliver(c.at("r6"), "r4", "WATCHING 0 r5", 1);
  EXPECT_EQ(c.at("r6").role(), Role::kWatcher);
  EXPECT_EQ(c.at("r6").holder(), "r5");
}

// Who may need this robot's ENDPOINT: a teammate that announced itself without any range.
TEST(TeamCoordinator, AMateWithoutARangeIsOneThatAnnouncedNoneAndIsStillActive) {
  Coordinator c("r4", std::vector<std::string>{"r5", "r6"}, 0.5);
  EXPECT_FALSE(c.AnyMateWithoutRange());  // not heard yet: nothing known
  c.OnReady("r5", 9.0);
  EXPECT_FALSE(c.AnyMateWithoutRange());
  c.OnReady("r6", std::nullopt);  // r6 has not found the beacon
  EXPECT_TRUE(c.AnyMateWithoutRange());
  c.OnReady("r6", 7.5);  // its first position report
  EXPECT_FALSE(c.AnyMateWithoutRange());
  Coordinator d("r4", std::vector<std::string>{"r5", "r6"}, 0.5);
  d.OnReady("r5", 9.0);
  Deliver(d, "r6", "WATCHING 0 r5", 1);  // post-START without a range heard
  EXPECT_TRUE(d.AnyMateWithoutRange());
  d.OnTeammateLost("r6", 2);
  EXPECT_FALSE(d.AnyMateWithoutRange());  // a lost teammate needs nothing
  Coordinator e("r4", std::string("r5"), 0.5);
  e.OnReady("r5", std::nullopt);
  e.OnStopped("r5", std::nullopt, std::nullopt);
  EXPECT_FALSE(e.AnyMateWithoutRange());  // nor one that has ended
}

TEST(TeamCoordinator, LeapfrogHandsToTheFarthestBehindByName) {
  Coordinator c("r5", std::vector<std::string>{"r4", "r6"}, 0.5);
  c.OnWatching("r4", 0, std::string("r5"), 1);
  ASSERT_EQ(c.role(), Role::kMover);
  c.OnReady("r4", 6.0);
  c.OnReady("r6", 8.0);
  EXPECT_EQ(c.FinishBound(), 1);
  EXPECT_EQ(c.StandingText(), "WATCHING 1 r6");
  // r4 re-announces an old hand-off naming r5: stale, r5 stays a watcher.
  c.OnWatching("r4", 0, std::string("r5"), 2);
  EXPECT_EQ(c.role(), Role::kWatcher);
  c.OnMoving("r6", 1);
  c.OnWatching("r6", 2, std::string("r5"), 3);
  EXPECT_EQ(c.role(), Role::kMover);
  EXPECT_EQ(c.turn(), 2);
}

TEST(TeamCoordinator, AHandOffNamingAnotherRobotNeverMovesThisOne) {
  Coordinator c("r4", std::vector<std::string>{"r5", "r6"}, 0.5);
  c.OnMoving("r5", 0);
  for (int turn = 1; turn < 20; ++turn) {
    c.OnWatching("r5", turn, std::string("r6"), turn);
    c.OnWatching("r6", turn, std::nullopt, turn);  // no name in a team: not a hand-off
    EXPECT_EQ(c.role(), Role::kWatcher);
  }
  EXPECT_EQ(c.turn(), 19);
}

TEST(TeamCoordinator, EndingHandsTheTurnOnWithStopped) {
  Coordinator c("r4", std::vector<std::string>{"r5", "r6"}, 0.5);
  c.OnWatching("r5", 3, std::string("r4"), 1);
  ASSERT_EQ(c.role(), Role::kMover);
  c.OnReady("r5", 2.0);
  c.OnReady("r6", 5.0);
  c.FinishMission();
  EXPECT_EQ(c.StandingText(), "STOPPED 4 r6");
  Coordinator r6("r6", std::vector<std::string>{"r4", "r5"}, 0.5);
  r6.OnMoving("r4", 3);
  Deliver(r6, "r4", "STOPPED 4 r6", 2);
  EXPECT_EQ(r6.role(), Role::kMover);
  EXPECT_TRUE(r6.teammate_stopped("r4"));
  // The last one left bounding finishes alone.
  r6.OnStopped("r5", std::nullopt, std::nullopt);
  EXPECT_EQ(r6.FinishBound(), std::nullopt);
  EXPECT_EQ(r6.role(), Role::kSolo);
}

TEST(TeamCoordinator, LostMoverIsReplacedByTheDecidersChoiceAfterEveryoneWatches) {
  Coordinator r4("r4", std::vector<std::string>{"r5", "r6"}, 0.5);
  Coordinator r6("r6", std::vector<std::string>{"r4", "r5"}, 0.5);
  for (Coordinator* c : {&r4, &r6}) c->OnMoving("r5", 2);
  r4.SetOwnRange(3.0);
  r4.OnReady("r6", 7.0);
  r4.OnTeammateLost("r5", 100);
  r6.OnTeammateLost("r5", 105);
  EXPECT_EQ(r4.role(), Role::kWatcher);                // waits for r6 to say it is watching
  Deliver(r4, "r6", "WATCHING 2 r5", 90);              // sent before the loss: not enough
  EXPECT_EQ(r4.StandingText(), "WATCHING 2 r5");
  Deliver(r4, "r6", "WATCHING 2 r5", 110);
  EXPECT_EQ(r4.StandingText(), "WATCHING 3 r6");       // r4 (first name) decides: r6 is behind
  EXPECT_EQ(r6.role(), Role::kWatcher);                // r6 is not the decider
  Deliver(r6, "r4", *r4.StandingText(), 111);
  EXPECT_EQ(r6.role(), Role::kMover);
  EXPECT_EQ(r6.turn(), 3);
}

TEST(TeamCoordinator, LosingTheWholeTeamLeavesThisRobotAlone) {
  Coordinator pair("r4", "r5", 0.5);
  pair.OnCompanionMoving(0);
  pair.OnTeammateLost("r5", 1);
  EXPECT_TRUE(pair.alone());
  EXPECT_EQ(pair.role(), Role::kWatcher);  // the pair's survivor stops: the caller's decision
  Coordinator trio("r4", std::vector<std::string>{"r5", "r6"}, 0.5);
  trio.OnMoving("r5", 0);
  trio.OnTeammateLost("r6", 1);
  EXPECT_FALSE(trio.alone());
  trio.OnTeammateLost("r5", 2);
  EXPECT_TRUE(trio.alone());
}

TEST(TeamCoordinator, PairTextsAreTheTwoRobotProtocol) {
  Coordinator c("r4", "r5", 0.5);
  c.OnCompanionWatching(0);
  EXPECT_EQ(c.StandingText(), "MOVING 0");
  EXPECT_EQ(c.FinishBound(), 1);
  EXPECT_EQ(c.StandingText(), "WATCHING 1");
  c.OnCompanionWatching(2);
  c.FinishMission();
  EXPECT_EQ(c.StandingText(), "STOPPED");
}

// The search: N coordinators, each with a log of the standing texts it announced (stamped with
// the step). A step is one of: a robot re-announces; a message from some log is delivered to
// a teammate (any entry after the last one it took from that sender, so later entries may be
// skipped = lost, or, in the "stale" variant, any entry at all = duplicates and stale
// re-deliveries); the mover finishes its bound or the mission; one robot is lost and its
// teammates see it at different later steps (its messages stop reaching a robot once that robot
// saw it lost, and are in flight no longer than until the first one does). After every step, no
// two live robots may be moving.
struct Sim {
  std::vector<std::string> names;
  std::vector<Coordinator> robots;
  std::vector<std::vector<std::pair<std::int64_t, std::string>>> logs;
  std::vector<std::vector<std::size_t>> taken;  // [receiver][sender]: entries taken
  std::vector<double> range;
  std::vector<int> bounds;
  std::optional<std::size_t> lost;
  std::optional<std::int64_t> first_seen_lost;
  std::vector<bool> saw_lost;
};

int CountMovers(const Sim& s) {
  int movers = 0;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.lost != i && Moving(s.robots[i].role())) ++movers;
  }
  return movers;
}

// Returns the number of steps at which some robot was moving (progress), or -1 on a violation.
int RunSchedule(std::size_t n, std::uint32_t seed, bool stale, bool with_loss) {
  std::mt19937 rng(seed);
  Sim s;
  const std::vector<std::string> pool = {"alpha", "r4", "r5", "r6", "zed"};
  for (std::size_t i = 0; i < n; ++i) s.names.push_back(pool[i]);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    s.robots.emplace_back(s.names[i], Others(s.names, s.names[i]), 0.5);
    s.range.push_back(std::round(unit(rng) * 8.0 * 2) / 2 + 2.0);  // ties happen
  }
  s.logs.resize(n);
  s.taken.assign(n, std::vector<std::size_t>(n, 0));
  s.bounds.assign(n, 0);
  s.saw_lost.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) s.robots[i].SetOwnStartRange(s.range[i]);
  int progress = 0;
  for (std::int64_t step = 1; step <= 600; ++step) {
    const std::size_t a = rng() % n;
    const double what = unit(rng);
    if (s.lost == a) continue;
    Coordinator& c = s.robots[a];
    if (what < 0.3) {
      if (const auto text = c.StandingText()) s.logs[a].push_back({step, *text});
      if (c.team_past_start()) {  // position reports, as BoundingBehavior::Announce
        s.logs[a].push_back({step, protocol::FormatMessage(MessageType::kReady, s.range[a])});
      }
    } else if (what < 0.8) {
      const std::size_t from = rng() % n;
      if (from == a || s.logs[from].empty()) continue;
      if (s.lost == from && (s.saw_lost[a] || s.first_seen_lost)) continue;
      std::size_t& next = s.taken[a][from];
      std::size_t pick = 0;
      if (stale) {
        pick = rng() % s.logs[from].size();
      } else {
        if (next >= s.logs[from].size()) continue;
        pick = next + rng() % std::min<std::size_t>(3, s.logs[from].size() - next);
      }
      next = std::max(next, pick + 1);
      Deliver(c, s.names[from], s.logs[from][pick].second, s.logs[from][pick].first);
    } else if (what < 0.9) {
      if (c.role() == Role::kMover || c.role() == Role::kSolo) {
        s.range[a] = std::max(0.5, s.range[a] - 2.0);
        c.SetOwnRange(s.range[a]);
        if (++s.bounds[a] >= 3) {
          c.FinishMission();
        } else if (c.role() == Role::kMover) {
          c.FinishBound();
        }
      }
    } else if (with_loss && n >= 3) {
      if (!s.lost && unit(rng) < 0.05) {
        s.lost = a;
      } else if (s.lost) {
        const std::size_t b = rng() % n;
        if (b != *s.lost && !s.saw_lost[b]) {
          s.saw_lost[b] = true;
          if (!s.first_seen_lost) s.first_seen_lost = step;
          s.robots[b].OnTeammateLost(s.names[*s.lost], step);
        }
      }
    }
    const int movers = CountMovers(s);
    if (movers > 1) {
      ADD_FAILURE() << "two movers: n=" << n << " seed=" << seed << " stale=" << stale
                    << " loss=" << with_loss << " step=" << step;
      return -1;
    }
    progress += movers;
  }
  return progress;
}

TEST(TeamCoordinatorSearch, NoScheduleMakesTwoMovers) {
  int progressed = 0, runs = 0;
  for (std::size_t n = 2; n <= 5; ++n) {
    for (std::uint32_t seed = 1; seed <= 400; ++seed) {
      for (const bool stale : {false, true}) {
        for (const bool loss : {false, true}) {
          const int progress = RunSchedule(n, seed * 7919 + static_cast<std::uint32_t>(n), stale,
                                           loss);
          ASSERT_GE(progress, 0);
          ++runs;
          if (progress > 0) ++progressed;
        }
      }
    }
  }
  // The search is not vacuous: most schedules get someone moving.
  EXPECT_GT(progressed, runs * 3 / 4);
}

}  // namespace
}  // namespace overwatch::behavior
