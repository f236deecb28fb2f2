#include "overwatch/mission/message_channel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace overwatch::mission {
namespace {

constexpr std::int64_t kChannelMs = 1'000'000;

protocol::RobotMessage Msg(const std::string& sender, std::uint32_t number) {
  return protocol::RobotMessage{sender, "MOVING " + std::to_string(number), 0, number};
}

std::vector<std::uint32_t> Numbers(const std::vector<protocol::RobotMessage>& messages) {
  std::vector<std::uint32_t> out;
  for (const auto& m : messages) out.push_back(m.number);
  return out;
}

TEST(MessageChannel, DeliversToEveryOtherLineButNotBackToTheSender) {
  MessageChannel channel({"r4", "r5", "r6"}, {});
  channel.Publish("r4", Msg("r4", 1), 0);
  EXPECT_TRUE(channel.Receive("r4", 0).empty());
  EXPECT_EQ(Numbers(channel.Receive("r5", 0)), std::vector<std::uint32_t>{1});
  EXPECT_EQ(Numbers(channel.Receive("r6", 0)), std::vector<std::uint32_t>{1});
  EXPECT_TRUE(channel.Receive("r5", 0).empty());
  EXPECT_EQ(channel.counts().sent, 1u);
  EXPECT_EQ(channel.counts().received, 2u);
  EXPECT_EQ(channel.counts().dropped, 0u);
}

TEST(MessageChannel, FixedDelayHoldsMessagesUntilDue) {
  ChannelOptions options;
  options.delay_s = 0.25;
  MessageChannel channel({"r4", "r5"}, options);
  channel.Publish("r4", Msg("r4", 1), 100 * kChannelMs);
  EXPECT_TRUE(channel.Receive("r5", 349 * kChannelMs).empty());
  EXPECT_EQ(channel.counts().in_flight, 1u);
  EXPECT_EQ(channel.Receive("r5", 350 * kChannelMs).size(), 1u);
  EXPECT_EQ(channel.counts().in_flight, 0u);
}

TEST(MessageChannel, JitterNeverReordersOneLine) {
  ChannelOptions options;
  options.jitter_s = 0.5;
  options.seed = 7;
  MessageChannel channel({"r4", "r5"}, options);
  for (std::uint32_t n = 1; n <= 50; ++n) channel.Publish("r4", Msg("r4", n), n * kChannelMs);
  const auto got = Numbers(channel.Receive("r5", 2000 * kChannelMs));
  ASSERT_EQ(got.size(), 50u);
  for (std::uint32_t n = 1; n <= 50; ++n) EXPECT_EQ(got[n - 1], n);
}

TEST(MessageChannel, JitterSpreadsLatencyOverItsRange) {
  ChannelOptions options;
  options.delay_s = 0.1;
  options.jitter_s = 1.0;
  options.seed = 3;
  MessageChannel channel({"r4", "r5"}, options);
  // One message every 2 s, so the order floor never applies; poll at 1 ms to time deliveries.
  std::vector<double> latency_s;
  for (std::uint32_t n = 0; n < 100; ++n) {
    const std::int64_t sent = n * 2000 * kChannelMs;
    channel.Publish("r4", Msg("r4", n + 1), sent);
    for (std::int64_t t = sent; t < sent + 2000 * kChannelMs; t += kChannelMs) {
      if (!channel.Receive("r5", t).empty()) {
        latency_s.push_back(static_cast<double>(t - sent) / 1e9);
        break;
      }
    }
  }
  ASSERT_EQ(latency_s.size(), 100u);
  const auto [lo, hi] = std::minmax_element(latency_s.begin(), latency_s.end());
  EXPECT_GE(*lo, 0.1);
  EXPECT_LT(*lo, 0.2);
  EXPECT_GT(*hi, 1.0);
  EXPECT_LE(*hi, 1.101);
}

TEST(MessageChannel, SeededLossIsRepeatableAndNearItsProbability) {
  ChannelOptions options;
  options.loss_probability = 0.3;
  options.seed = 11;
  auto run = [&options] {
    MessageChannel channel({"r4", "r5"}, options);
    for (std::uint32_t n = 1; n <= 2000; ++n) channel.Publish("r4", Msg("r4", n), 0);
    return Numbers(channel.Receive("r5", 0));
  };
  const auto first = run();
  EXPECT_EQ(first, run());
  EXPECT_NEAR(static_cast<double>(first.size()) / 2000.0, 0.7, 0.04);
}

TEST(MessageChannel, DifferentSeedsLoseDifferentMessages) {
  ChannelOptions a;
  a.loss_probability = 0.5;
  a.seed = 1;
  ChannelOptions b = a;
  b.seed = 2;
  MessageChannel ca({"r4", "r5"}, a);
  MessageChannel cb({"r4", "r5"}, b);
  for (std::uint32_t n = 1; n <= 100; ++n) {
    ca.Publish("r4", Msg("r4", n), 0);
    cb.Publish("r4", Msg("r4", n), 0);
  }
  EXPECT_NE(Numbers(ca.Receive("r5", 0)), Numbers(cb.Receive("r5", 0)));
}

TEST(MessageChannel, DropNthCountsMessagesAcrossAllLines) {
  MessageChannel channel({"r4", "r5"}, {});
  channel.DropNth(3);
  channel.Publish("r4", Msg("r4", 1), 0);  // 1
  channel.Publish("r5", Msg("r5", 1), 0);  // 2
  channel.Publish("r4", Msg("r4", 2), 0);  // 3: dropped
  channel.Publish("r4", Msg("r4", 3), 0);  // 4
  EXPECT_EQ(Numbers(channel.Receive("r5", 0)), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(Numbers(channel.Receive("r4", 0)), std::vector<std::uint32_t>{1});
  EXPECT_EQ(channel.counts().dropped, 1u);
  EXPECT_EQ(channel.counts().sent, 4u);
  EXPECT_EQ(channel.counts().received, 3u);
}

TEST(MessageChannel, PredicateSeesTheMessage) {
  MessageChannel channel({"r4", "r5"}, {});
  channel.SetDropPredicate([](std::uint64_t, const protocol::RobotMessage& m) {
    return m.text.rfind("DANGER", 0) == 0;
  });
  channel.Publish("r4", {"r4", "DANGER", 0, 1}, 0);
  channel.Publish("r4", {"r4", "WATCHING", 0, 2}, 0);
  EXPECT_EQ(Numbers(channel.Receive("r5", 0)), std::vector<std::uint32_t>{2});
}

TEST(MessageChannel, DropHookDoesNotShiftTheLossSequence) {
  ChannelOptions options;
  options.loss_probability = 0.5;
  options.seed = 5;
  MessageChannel plain({"r4", "r5"}, options);
  MessageChannel hooked({"r4", "r5"}, options);
  hooked.DropNth(1);
  for (std::uint32_t n = 1; n <= 40; ++n) {
    plain.Publish("r4", Msg("r4", n), 0);
    hooked.Publish("r4", Msg("r4", n), 0);
  }
  auto expected = Numbers(plain.Receive("r5", 0));
  if (!expected.empty() && expected.front() == 1) expected.erase(expected.begin());
  EXPECT_EQ(Numbers(hooked.Receive("r5", 0)), expected);
}

TEST(MessageChannel, RejectsBadOptionsAndNames) {
  ChannelOptions bad;
  bad.loss_probability = 1.5;
  EXPECT_THROW(MessageChannel({"r4", "r5"}, bad), std::invalid_argument);
  bad = {};
  bad.delay_s = -0.1;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  EXPECT_THROW(MessageChannel({"r4", "r4"}, {}), std::invalid_argument);
  MessageChannel channel({"r4", "r5"}, {});
  EXPECT_THROW(channel.Publish("r9", Msg("r9", 1), 0), std::out_of_range);
  EXPECT_THROW(channel.Receive("r9", 0), std::out_of_range);
}

TEST(MessageChannel, ValidateNamesTheField) {
  ChannelOptions bad;
  bad.jitter_s = 100;
  try {
    bad.Validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("jitter_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace overwatch::mission
