// The impairment a lab link applies, measured with UDP probes across real namespaces: one-way
// delay (median within 1 ms of the request), loss (within 2 points at 10,000 packets), jitter and
// packet order, rate, per direction, and sim time scaled to wall time by --rtf.
#include "lab_support.hpp"

namespace overwatch::netlab::testing {
namespace {

double Median(const nlohmann::json& j) { return j.at("delay_ms").at("median").get<double>(); }

TEST(LinkMeasured, DelayUpAppliesToWhatTheRobotSendsOnly) {
  SKIP_UNLESS_ROOT();
  Lab lab({"--robots", "r4,r5", "--link", "r4.up:delay_ms=20"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const nlohmann::json up = Probe(lab, "r4", "base", 200, 5000);
  ASSERT_FALSE(up.empty());
  EXPECT_NEAR(Median(up), 20.0, 1.0) << up.dump();
  EXPECT_GE(up.at("delay_ms").at("min").get<double>(), 19.5) << up.dump();
  EXPECT_EQ(up.at("received"), 200);
  const nlohmann::json down = Probe(lab, "base", "r4", 200, 5000);
  ASSERT_FALSE(down.empty());
  EXPECT_LT(Median(down), 1.0) << down.dump();
  ::testing::Test::RecordProperty("up_median_ms", std::to_string(Median(up)));
}

TEST(LinkMeasured, DelayDownAndSimTimeScaledByTheRealTimeFactor) {
  SKIP_UNLESS_ROOT();
  // 60 ms of sim time at rtf 2: 30 ms of wall time.
  Lab lab({"--robots", "r4", "--rtf", "2", "--link", "r4.down:delay_ms=60"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const nlohmann::json down = Probe(lab, "base", "r4", 200, 5000);
  ASSERT_FALSE(down.empty());
  EXPECT_NEAR(Median(down), 30.0, 1.0) << down.dump();
  ::testing::Test::RecordProperty("down_median_ms", std::to_string(Median(down)));
}

TEST(LinkMeasured, RobotToRobotCrossesTheSendersUpAndTheReceiversDown) {
  SKIP_UNLESS_ROOT();
  Lab lab({"--robots", "r4,r5", "--link", "r4.up:delay_ms=10", "--link", "r5.down:delay_ms=15"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const nlohmann::json j = Probe(lab, "r4", "r5", 200, 5000);
  ASSERT_FALSE(j.empty());
  EXPECT_NEAR(Median(j), 25.0, 1.0) << j.dump();
  const nlohmann::json back = Probe(lab, "r5", "r4", 200, 5000);
  ASSERT_FALSE(back.empty());
  EXPECT_LT(Median(back), 1.0) << back.dump();
}

// The loss is the kernel's random draw (iptables statistic), which cannot be seeded. At 1,000
// packets the standard error at 35 % is 1.5 points, so "within 3 points" would fail about one
// run in twenty by chance alone; at 10,000 it is 0.48 points, and 2 points is over 4 of them:
// a stricter claim than 3 points at 1,000 that fails only when the loss applied is wrong.
TEST(LinkMeasured, LossEachWayWithinTwoPointsAtTenThousandPackets) {
  SKIP_UNLESS_ROOT();
  Lab lab({"--robots", "r4", "--link", "r4.up:loss=0.2", "--link", "r4.down:loss=0.35"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const nlohmann::json up = Probe(lab, "r4", "base", 10000, 200);
  const nlohmann::json down = Probe(lab, "base", "r4", 10000, 200);
  ASSERT_FALSE(up.empty());
  ASSERT_FALSE(down.empty());
  EXPECT_NEAR(up.at("loss").get<double>(), 0.20, 0.02) << up.dump();
  EXPECT_NEAR(down.at("loss").get<double>(), 0.35, 0.02) << down.dump();
  EXPECT_EQ(up.at("duplicates"), 0);
  ::testing::Test::RecordProperty("up_loss", std::to_string(up.at("loss").get<double>()));
  ::testing::Test::RecordProperty("down_loss", std::to_string(down.at("loss").get<double>()));
  // The counters the run's report gets agree with what the probes saw.
  const std::string counters = ::testing::TempDir() + "/netlab_counters.txt";
  ASSERT_EQ(RunCommand({"/bin/bash", NetnsSh(), "counters", lab.tag(), counters}).code, 0);
  const std::string text = Slurp(counters);
  EXPECT_NE(text.find("r4 up packets="), std::string::npos) << text;
  EXPECT_NE(text.find("delayed="), std::string::npos) << "loss up goes through a delayer: " << text;
}

TEST(LinkMeasured, JitterSpreadsDelaysReorderingOnlyWhenAsked) {
  SKIP_UNLESS_ROOT();
  Lab lab({"--robots", "r4,r5", "--link", "r4.up:delay_ms=20,jitter_ms=10,order=reorder",
           "--link", "r5.up:delay_ms=20,jitter_ms=10"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const nlohmann::json reorder = Probe(lab, "r4", "base", 500, 2000);
  ASSERT_FALSE(reorder.empty());
  EXPECT_NEAR(Median(reorder), 20.0, 1.0) << reorder.dump();
  // Delays are drawn in [10, 30] ms. A packet is never released early, so the minimum is a
  // hard bound. The maximum is not: it includes how late the loaded host ran the delayer
  // (36.8 ms once, with CI's tests in parallel). So the upper bound is on p95, which is 29 ms for
  // the draw, plus 2 ms for the host.
  EXPECT_GE(reorder.at("delay_ms").at("min").get<double>(), 9.5);
  EXPECT_LE(reorder.at("delay_ms").at("p95").get<double>(), 31.0) << reorder.dump();
  EXPECT_GT(reorder.at("reordered").get<int>(), 0);
  // Keep order: never overtaken; never faster than the smallest delay; delays only grow.
  const nlohmann::json keep = Probe(lab, "r5", "base", 500, 2000);
  ASSERT_FALSE(keep.empty());
  EXPECT_EQ(keep.at("reordered"), 0) << keep.dump();
  EXPECT_GE(keep.at("delay_ms").at("min").get<double>(), 9.5);
  EXPECT_GT(Median(keep), Median(reorder) - 1.0);
  ::testing::Test::RecordProperty("keep_median_ms", std::to_string(Median(keep)));
}

TEST(LinkMeasured, RateLimitsThroughput) {
  SKIP_UNLESS_ROOT();
  Lab lab({"--robots", "r4", "--link", "r4.up:rate_kbit=1000"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  // 1000-byte payloads (1042 on the wire) every 4 ms: about 2,080 kbit offered, twice the rate.
  const nlohmann::json j = Probe(lab, "r4", "base", 600, 4000, 1000);
  ASSERT_FALSE(j.empty());
  EXPECT_NEAR(j.at("throughput_kbit").get<double>(), 1000.0, 100.0) << j.dump();
  EXPECT_GT(j.at("loss").get<double>(), 0.3) << "offered twice the rate: " << j.dump();
  ::testing::Test::RecordProperty("throughput_kbit", std::to_string(j.at("throughput_kbit").get<double>()));
}

}  // namespace
}  // namespace overwatch::netlab::testing
