// Link options -> per robot, per direction parameters; the sim -> wall conversion; every bad
// option rejected with a message naming the option, key and value.
#include <gtest/gtest.h>

#include "overwatch/netlab/link_plan.hpp"

namespace overwatch::netlab {
namespace {

const std::vector<std::string> kRobots{"r4", "r5"};

LinkPlan Plan(LinkParams all, std::vector<std::string> specs) {
  return LinkPlan(kRobots, LinkOptions{all, std::move(specs)});
}

TEST(LinkPlan, GlobalOptionsApplyToEveryLinkBothWays) {
  LinkParams all;
  all.delay_ms = 200;
  all.loss = 0.2;
  const LinkPlan plan = Plan(all, {});
  for (const auto& r : kRobots) {
    for (const Direction d : {Direction::kUp, Direction::kDown}) EXPECT_EQ(plan.At(r, d), all);
  }
  EXPECT_TRUE(plan.Impaired());
  EXPECT_FALSE(Plan(LinkParams{}, {}).Impaired());
}

TEST(LinkPlan, MoreSpecificSelectorWinsWhateverTheOrder) {
  LinkParams all;
  all.delay_ms = 10;
  const LinkPlan plan = Plan(all, {"r5.up:delay_ms=30", "r5:delay_ms=500,loss=0.3", "r5:loss=0.1"});
  EXPECT_EQ(plan.At("r4", Direction::kUp).delay_ms, 10);
  EXPECT_EQ(plan.At("r5", Direction::kUp).delay_ms, 30);      // r5.up beats r5
  EXPECT_EQ(plan.At("r5", Direction::kDown).delay_ms, 500);
  EXPECT_EQ(plan.At("r5", Direction::kUp).loss, 0.1);         // later r5 spec, key by key
  EXPECT_EQ(plan.At("r5", Direction::kDown).loss, 0.1);
}

TEST(LinkPlan, OrderRateAndJitterKeys) {
  const LinkPlan plan = Plan({}, {"r4.down:delay_ms=40,jitter_ms=40,order=reorder,rate_kbit=256"});
  const LinkParams& p = plan.At("r4", Direction::kDown);
  EXPECT_EQ(p.order, Order::kReorder);
  EXPECT_EQ(p.rate_kbit, 256);
  EXPECT_EQ(p.jitter_ms, 40);
  EXPECT_EQ(plan.At("r4", Direction::kUp).order, Order::kKeep);
}

std::string ErrorOf(const std::vector<std::string>& specs, LinkParams all = {}) {
  try {
    Plan(all, specs);
  } catch (const LinkSpecError& e) {
    return e.what();
  }
  return "";
}

TEST(LinkPlan, BadSpecsNameTheSpecKeyAndValue) {
  struct Case { std::string spec; std::vector<std::string> expect; };
  const std::vector<Case> cases{
      {"r5", {"--link 'r5'", "ROBOT[.up|.down]:KEY=VALUE"}},
      {"r5:", {"--link 'r5:'"}},
      {":delay_ms=1", {"--link ':delay_ms=1'"}},
      {"r9:delay_ms=1", {"robot 'r9'", "r4, r5"}},
      {"r5.sideways:delay_ms=1", {"direction 'sideways'"}},
      {"5r:delay_ms=1", {"robot '5r'"}},
      {"r5:dealy_ms=1", {"unknown key 'dealy_ms'", "delay_ms, jitter_ms"}},
      {"r5:delay_ms=abc", {"delay_ms 'abc' is not a number"}},
      {"r5:delay_ms=", {"delay_ms '' is not a number"}},
      {"r5:delay_ms=nan", {"'nan'"}},
      {"r5:delay_ms=-1", {"delay_ms -1 must be in [0, 60000]"}},
      {"r5:delay_ms=70000", {"delay_ms 70000"}},
      {"r5:loss=1.5", {"loss 1.5 must be in [0, 1]"}},
      {"r5:rate_kbit=0.5", {"rate_kbit 0.5", "0 (unlimited)"}},
      {"r5:order=random", {"order 'random' must be keep or reorder"}},
      {"r5:delay_ms=1,delay_ms=2", {"key 'delay_ms' given twice"}},
      {"r5:delay_ms=1,", {"''"}},
      {"r5:delay_ms=10,jitter_ms=20", {"link r5.up", "jitter_ms 20 exceeds delay_ms 10"}},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf({c.spec});
    ASSERT_FALSE(error.empty()) << c.spec << " was accepted";
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    for (const std::string& e : c.expect) EXPECT_NE(error.find(e), std::string::npos) << error;
  }
}

TEST(LinkPlan, AValueOverriddenLaterIsStillChecked) {
  EXPECT_NE(ErrorOf({"r5:loss=7", "r5.up:loss=0", "r5.down:loss=0"}).find("loss 7"), std::string::npos);
}

TEST(LinkPlan, GlobalValuesAreParsedAndChecked) {
  EXPECT_EQ(ParseValue("--link-delay-ms", "delay_ms", "12.5"), 12.5);
  for (const std::string bad : {"x", "1e999", "-3", "inf"}) {
    try {
      ParseValue("--link-delay-ms", "delay_ms", bad);
      ADD_FAILURE() << bad;
    } catch (const LinkSpecError& e) {
      EXPECT_NE(std::string(e.what()).find("--link-delay-ms"), std::string::npos) << e.what();
    }
  }
  LinkParams all;
  all.delay_ms = 5;
  all.jitter_ms = 6;
  EXPECT_NE(ErrorOf({}, all).find("jitter_ms 6 exceeds delay_ms 5"), std::string::npos);
}

TEST(WallLink, DelaysDivideAndRatesMultiplyByTheRealTimeFactor) {
  LinkParams p;
  p.delay_ms = 200;
  p.jitter_ms = 50;
  p.loss = 0.2;
  p.rate_kbit = 256;
  const WallLink w = ToWall(p, 2.0, 7);
  EXPECT_EQ(w.delay_us, 100000);
  EXPECT_EQ(w.jitter_us, 25000);
  EXPECT_EQ(w.rate_kbit, 512);
  EXPECT_EQ(w.loss, 0.2);
  EXPECT_EQ(w.seed, 7u);
  EXPECT_EQ(ToWall(p, 0.5, 7).delay_us, 400000);
  EXPECT_EQ(ToWall(LinkParams{}, 3, 1).rate_kbit, 0);  // unlimited stays unlimited
}

TEST(WallLink, DelayerOnlyWhereNeeded) {
  WallLink w;
  EXPECT_FALSE(w.NeedsDelayer(Direction::kUp));
  w.loss = 0.1;
  EXPECT_TRUE(w.NeedsDelayer(Direction::kUp));     // the drop must come after send() returned
  EXPECT_FALSE(w.NeedsDelayer(Direction::kDown));  // a receiver-side drop is silent anyway
  w.loss = 0;
  w.delay_us = 1;
  EXPECT_TRUE(w.NeedsDelayer(Direction::kDown));
}

TEST(LinkSeed, DistinctPerRobotAndDirectionStablePerRunSeed) {
  EXPECT_EQ(LinkSeed(1, "r4", Direction::kUp), LinkSeed(1, "r4", Direction::kUp));
  EXPECT_NE(LinkSeed(1, "r4", Direction::kUp), LinkSeed(1, "r4", Direction::kDown));
  EXPECT_NE(LinkSeed(1, "r4", Direction::kUp), LinkSeed(1, "r5", Direction::kUp));
  EXPECT_NE(LinkSeed(1, "r4", Direction::kUp), LinkSeed(2, "r4", Direction::kUp));
}

}  // namespace
}  // namespace overwatch::netlab
