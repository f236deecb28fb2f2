#include "overwatch/core/behavior/messenger.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace overwatch::behavior {
namespace {

constexpr std::int64_t kMs = 1'000'000;

using protocol::MakeMessage;
using protocol::MessageType;
using protocol::RobotMessage;

std::vector<RobotMessage> FlushAt(Messenger& m, std::int64_t t_ns) {
  std::vector<RobotMessage> out;
  m.Flush(t_ns, out);
  return out;
}

TEST(Messenger, StateIsSentAtOnceThenReannouncedEveryPeriod) {
  Messenger m("r4", "r5", MessengerOptions{});
  m.SetStanding(Channel::kState, {"READY 8.00"});
  std::vector<std::int64_t> sent_at;
  for (std::int64_t t = 0; t <= 3500 * kMs; t += 50 * kMs) {
    for (const RobotMessage& msg : FlushAt(m, t)) {
      EXPECT_EQ(msg.text, "READY 8.00");
      EXPECT_EQ(msg.sender, "r4");
      EXPECT_EQ(msg.stamp_ns, t);
      sent_at.push_back(t);
    }
  }
  EXPECT_EQ(sent_at, (std::vector<std::int64_t>{0, 1000 * kMs, 2000 * kMs, 3000 * kMs}));
}

TEST(Messenger, ANewStateTextGoesOutImmediately) {
  Messenger m("r4", "r5", MessengerOptions{});
  m.SetStanding(Channel::kState, {"MOVING 0"});
  ASSERT_EQ(FlushAt(m, 0).size(), 1u);
  EXPECT_TRUE(FlushAt(m, 100 * kMs).empty());
  m.SetStanding(Channel::kState, {"MOVING 0"});  // unchanged: nothing new
  EXPECT_TRUE(FlushAt(m, 150 * kMs).empty());
  m.SetStanding(Channel::kState, {"WATCHING 1"});
  const auto out = FlushAt(m, 200 * kMs);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].text, "WATCHING 1");
  EXPECT_TRUE(FlushAt(m, 1100 * kMs).empty());
  EXPECT_EQ(FlushAt(m, 1200 * kMs).size(), 1u);
}

TEST(Messenger, PositionFollowsItsOwnPeriodNotItsChanges) {
  MessengerOptions options;
  options.position_period_s = 2.0;
  Messenger m("r4", "r5", options);
  m.SetStanding(Channel::kPosition, {"BEARING 10.00", "READY 5.00"});
  EXPECT_EQ(FlushAt(m, 0).size(), 2u);
  m.SetStanding(Channel::kPosition, {"BEARING 11.00", "READY 4.90"});
  EXPECT_TRUE(FlushAt(m, 500 * kMs).empty());
  const auto out = FlushAt(m, 2000 * kMs);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].text, "BEARING 11.00");
}

TEST(Messenger, NumbersStartAtOneAndIncrease) {
  Messenger m("r4", "r5", MessengerOptions{});
  m.SetStanding(Channel::kState, {"READY"});
  m.SendOnce("DANGER 12.00");
  const auto out = FlushAt(m, 0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].number, 1u);
  EXPECT_EQ(out[1].number, 2u);
  EXPECT_EQ(out[1].text, "DANGER 12.00");
  EXPECT_EQ(m.sent(), 2u);
  EXPECT_TRUE(FlushAt(m, 10 * kMs).empty());  // one-offs are not repeated
}

TEST(Messenger, ReceiveDropsDuplicatesStaleOwnStrangersAndGarbage) {
  Messenger m("r4", "r5", MessengerOptions{});
  const std::vector<RobotMessage> inbox = {
      MakeMessage("r5", "WATCHING 1", 0, 3), MakeMessage("r5", "WATCHING 1", 0, 3),
      MakeMessage("r5", "MOVING 0", 0, 2),   MakeMessage("r4", "STOPPED", 0, 9),
      MakeMessage("r9", "STOPPED", 0, 10),   MakeMessage("r5", "FLY AWAY", 0, 4),
      MakeMessage("r5", "STOPPED", 0, 5),
  };
  const std::vector<Incoming> got = m.Receive(inbox);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].parsed.type, MessageType::kWatching);
  EXPECT_EQ(got[0].parsed.argument, 1.0);
  EXPECT_EQ(got[1].parsed.type, MessageType::kStopped);
  EXPECT_EQ(got[1].number, 5u);
  EXPECT_EQ(m.received(), 2u);
  EXPECT_TRUE(m.Receive({MakeMessage("r5", "STOPPED", 0, 5)}).empty());
}

TEST(Messenger, OptionsAreValidated) {
  MessengerOptions bad;
  bad.reannounce_period_s = 0;
  try {
    bad.Validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reannounce_period_s"), std::string::npos);
  }
  EXPECT_THROW(Messenger("a", "b", bad), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::behavior
