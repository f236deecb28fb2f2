#include "overwatch/core/protocol/robot_message.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace overwatch::protocol {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool IsUnknown(std::string_view text) { return ParseMessage(text).type == MessageType::kUnknown; }

void ExpectRoundTrip(MessageType type, std::optional<double> argument, double tolerance) {
  const std::string text = FormatMessage(type, argument);
  const ParsedMessage parsed = ParseMessage(text);
  EXPECT_EQ(parsed.type, type) << text;
  ASSERT_EQ(parsed.argument.has_value(), argument.has_value()) << text;
  if (argument) {
    EXPECT_NEAR(*parsed.argument, *argument, tolerance) << text;
  }
}

TEST(MessageType, WatchingAndDangerAreDistinct) {
  static_assert(MessageType::kWatching != MessageType::kDanger);
  std::set<std::string_view> names;
  for (MessageType t : {MessageType::kBearing, MessageType::kMoving, MessageType::kWatching,
                        MessageType::kStopped, MessageType::kDanger, MessageType::kReady,
                        MessageType::kEndpoint, MessageType::kUnknown}) {
    names.insert(to_string(t));
  }
  EXPECT_EQ(names.size(), 8u);
  EXPECT_EQ(to_string(MessageType::kWatching), "WATCHING");
  EXPECT_EQ(to_string(MessageType::kDanger), "DANGER");
  EXPECT_EQ(to_string(MessageType::kUnknown), "UNKNOWN");
}

TEST(FormatMessage, WritesTheGrammarsText) {
  EXPECT_EQ(FormatMessage(MessageType::kBearing, 45.5), "BEARING 45.50");
  EXPECT_EQ(FormatMessage(MessageType::kBearing, -0.001), "BEARING 0.00");
  EXPECT_EQ(FormatMessage(MessageType::kMoving, 3.0), "MOVING 3");
  EXPECT_EQ(FormatMessage(MessageType::kWatching), "WATCHING");
  EXPECT_EQ(FormatMessage(MessageType::kReady, 12.345), "READY 12.35");
  EXPECT_EQ(FormatMessage(MessageType::kStopped), "STOPPED");
  EXPECT_EQ(FormatMessage(MessageType::kDanger), "DANGER");
}

TEST(RoundTrip, BearingAtTheLimitsAndInBetween) {
  for (double deg : {-360.0, -180.25, -0.01, 0.0, 0.01, 45.5, 359.99, 360.0}) {
    ExpectRoundTrip(MessageType::kBearing, deg, 0.005 + 1e-9);
  }
}

TEST(RoundTrip, SeededRandomBearingsAndDangers) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> deg(-360.0, 360.0);
  for (int i = 0; i < 2000; ++i) {
    ExpectRoundTrip(MessageType::kBearing, deg(rng), 0.005 + 1e-9);
    ExpectRoundTrip(MessageType::kDanger, deg(rng), 0.005 + 1e-9);
  }
}

TEST(RoundTrip, TurnsAreExact) {
  for (MessageType type : {MessageType::kMoving, MessageType::kWatching}) {
    ExpectRoundTrip(type, std::nullopt, 0);
    for (double turn : {0.0, 1.0, 17.0, 999999.0, 1000000.0}) ExpectRoundTrip(type, turn, 0);
  }
}

TEST(RoundTrip, ReadyRanges) {
  ExpectRoundTrip(MessageType::kReady, std::nullopt, 0);
  for (double range : {0.0, 0.004, 0.5, 12.34, 999999.995, 1e6}) {
    ExpectRoundTrip(MessageType::kReady, range, 0.005 + 1e-9);
  }
}

TEST(RoundTrip, StoppedAndDangerWithoutArgument) {
  ExpectRoundTrip(MessageType::kStopped, std::nullopt, 0);
  ExpectRoundTrip(MessageType::kDanger, std::nullopt, 0);
}

TEST(FormatMessage, RejectsWhatTheGrammarDoesNotAllow) {
  using T = MessageType;
  EXPECT_THROW(FormatMessage(T::kUnknown), std::invalid_argument);
  EXPECT_THROW(FormatMessage(T::kBearing), std::invalid_argument);
  EXPECT_THROW(FormatMessage(T::kStopped, 1.0), std::invalid_argument);
  for (double bad : {360.01, -360.5, kNaN, kInf, -kInf}) {
    EXPECT_THROW(FormatMessage(T::kBearing, bad), std::invalid_argument) << bad;
    EXPECT_THROW(FormatMessage(T::kDanger, bad), std::invalid_argument) << bad;
  }
  for (double bad : {-1.0, 1.5, 1000001.0, kNaN}) {
    EXPECT_THROW(FormatMessage(T::kMoving, bad), std::invalid_argument) << bad;
    EXPECT_THROW(FormatMessage(T::kWatching, bad), std::invalid_argument) << bad;
  }
  for (double bad : {-0.5, kInf, 1e6 + 0.01, 1e40, 1e300}) {
    EXPECT_THROW(FormatMessage(T::kReady, bad), std::invalid_argument) << bad;
  }
}

TEST(ParseMessage, EightyCharactersIsTheLimit) {
  const std::string at_limit = "BEARING 1." + std::string(70, '0');
  ASSERT_EQ(at_limit.size(), kMaxTextLength);
  EXPECT_EQ(ParseMessage(at_limit).type, MessageType::kBearing);
  EXPECT_TRUE(IsUnknown(at_limit + "0"));
}

// Found by the robot_message fuzz target (docs/fuzzing.md): a range this large parsed, but no
// text gives it back to 0.01 (doubles near 3e15 are 0.5 apart), and a 74-digit one did not even
// format back into 80 characters. Ranges are now bounded like turns.
TEST(ParseMessage, RangesAboveAMillionMetresAreUnknown) {
  EXPECT_TRUE(IsUnknown("READY 3100000063599999.00"));
  EXPECT_TRUE(IsUnknown("READY " + std::string(74, '9')));
  EXPECT_TRUE(IsUnknown("READY 1000000.01"));
  EXPECT_EQ(*ParseMessage("READY 1000000.00").argument, 1e6);
  ExpectRoundTrip(MessageType::kReady, *ParseMessage("READY 999999.99").argument, 0.005 + 1e-9);
}

TEST(ParseMessage, EmptyAndHugeInputsAreUnknown) {
  EXPECT_TRUE(IsUnknown(""));
  EXPECT_TRUE(IsUnknown(std::string(1 << 20, 'A')));
  std::string repeated;
  while (repeated.size() < (1u << 20)) repeated += "MOVING 1 ";
  EXPECT_TRUE(IsUnknown(repeated));
  EXPECT_TRUE(IsUnknown("STOPPED" + std::string(1 << 20, ' ')));
}

TEST(ParseMessage, NonAsciiAndControlBytesAreUnknown) {
  EXPECT_TRUE(IsUnknown("BEARING 12\xc2\xb0"));       // UTF-8 degree sign
  EXPECT_TRUE(IsUnknown("MOV\xc4\xb0NG"));            // UTF-8 dotted capital I
  EXPECT_TRUE(IsUnknown(std::string("MOVING\0 1", 9)));
  EXPECT_TRUE(IsUnknown(std::string("STOPPED\0", 8)));
  EXPECT_TRUE(IsUnknown("MOVING\t1"));
  EXPECT_TRUE(IsUnknown("STOPPED\n"));
  EXPECT_TRUE(IsUnknown("STOPPED\r"));
  for (int byte = 0x80; byte <= 0xff; ++byte) {
    EXPECT_TRUE(IsUnknown("READY" + std::string(1, static_cast<char>(byte)))) << byte;
  }
}

TEST(ParseMessage, MissingAndExtraWordsAreUnknown) {
  for (const char* text : {"BEARING", "BEARING ", "STOPPED NOW", "MOVING 1 2", "BEARING 1 2",
                           "READY 1 m", "DANGER 10 10", "WATCHING 3 ", "STOPPED 3",
                           "WATCHING 3 r5 r6", "MOVING 3 r5", "READY 1 r5", "DANGER 1 r5"}) {
    EXPECT_TRUE(IsUnknown(text)) << text;
  }
}

TEST(ParseMessage, NumbersOutOfRangeAreUnknown) {
  for (const char* text : {"BEARING 360.01", "BEARING -361", "DANGER 720", "MOVING 1000001",
                           "WATCHING 99999999999999999999999", "READY -0.5", "MOVING -1"}) {
    EXPECT_TRUE(IsUnknown(text)) << text;
  }
}

TEST(ParseMessage, NonDecimalNumberSpellingsAreUnknown) {
  for (const char* text :
       {"BEARING nan", "BEARING NaN", "BEARING inf", "BEARING -inf", "READY infinity",
        "BEARING 0x10", "MOVING 0x1", "BEARING 0x1p3", "BEARING 1e2", "BEARING +5",
        "BEARING .5", "BEARING 5.", "BEARING 1.2.3", "BEARING --5", "BEARING -", "BEARING 5-",
        "MOVING 1.0", "MOVING +1", "READY 1,5"}) {
    EXPECT_TRUE(IsUnknown(text)) << text;
  }
}

TEST(ParseMessage, StraySpacesAreUnknown) {
  for (const char* text : {" MOVING", "MOVING ", "MOVING  1", " STOPPED ", " ", "  "}) {
    EXPECT_TRUE(IsUnknown(text)) << "'" << text << "'";
  }
}

TEST(ParseMessage, KeywordsAreUpperCaseAndWhole) {
  for (const char* text : {"moving", "Moving 1", "stopped", "bearing 10", "Ready", "MOVINGX",
                           "MOVE", "STOP", "DANGERS", "UNKNOWN", "BEARING1"}) {
    EXPECT_TRUE(IsUnknown(text)) << text;
  }
}

TEST(ParseMessage, AcceptsEveryFormWithoutArgument) {
  EXPECT_EQ(ParseMessage("MOVING").type, MessageType::kMoving);
  EXPECT_EQ(ParseMessage("WATCHING").type, MessageType::kWatching);
  EXPECT_EQ(ParseMessage("READY").type, MessageType::kReady);
  EXPECT_EQ(ParseMessage("STOPPED").type, MessageType::kStopped);
  EXPECT_EQ(ParseMessage("DANGER").type, MessageType::kDanger);
  EXPECT_FALSE(ParseMessage("DANGER").argument.has_value());
}

TEST(ParseMessage, ReadsLeadingZerosAndNegativeZero) {
  EXPECT_DOUBLE_EQ(*ParseMessage("BEARING 007.50").argument, 7.5);
  EXPECT_EQ(*ParseMessage("MOVING 007").argument, 7.0);
  const ParsedMessage zero = ParseMessage("READY -0");
  EXPECT_EQ(zero.type, MessageType::kReady);
  EXPECT_FALSE(std::signbit(*zero.argument));
}

// Whatever arbitrary bytes are fed in, parsing returns and anything it accepts re-formats to a
// text that parses back to the same type.
TEST(ParseMessage, SeededFuzzNeverCrashesAndAcceptedTextsRoundTrip) {
  std::mt19937 rng(7);
  const std::vector<std::string> seeds = {"BEARING ", "MOVING ", "WATCHING ", "READY ",
                                          "STOPPED", "DANGER ", "-", "1", "9.", "0",
                                          "ENDPOINT ", " "};
  std::uniform_int_distribution<int> byte(0, 255), pick(0, 11), length(0, 100);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = seeds[pick(rng)];
    const int n = length(rng) % 6;
    for (int k = 0; k < n; ++k) {
      text += (k % 2 == 0) ? seeds[pick(rng)] : std::string(1, static_cast<char>(byte(rng)));
    }
    const ParsedMessage parsed = ParseMessage(text);
    if (parsed.type == MessageType::kUnknown) continue;
    ++accepted;
    const std::string again =
        parsed.point  ? FormatEndpoint(parsed.point->x_m, parsed.point->y_m)
        : parsed.next ? FormatHandOff(parsed.type, static_cast<int>(*parsed.argument),
                                      *parsed.next)
                      : FormatMessage(parsed.type, parsed.argument);
    EXPECT_EQ(ParseMessage(again).type, parsed.type) << text;
  }
  EXPECT_GT(accepted, 0);
}

TEST(Endpoint, RoundTripsBothCoordinatesToTheHundredth) {
  EXPECT_EQ(FormatEndpoint(10.004, -3.256), "ENDPOINT 10.00 -3.26");
  EXPECT_EQ(FormatEndpoint(-0.001, 0.0), "ENDPOINT 0.00 0.00");  // never "-0.00"
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-1e6, 1e6);
  for (int i = 0; i < 2000; ++i) {
    const double x = coordinate(rng), y = i % 2 ? coordinate(rng) : coordinate(rng) * 1e-5;
    const ParsedMessage p = ParseMessage(FormatEndpoint(x, y));
    ASSERT_EQ(p.type, MessageType::kEndpoint);
    ASSERT_TRUE(p.point);
    EXPECT_FALSE(p.argument);
    EXPECT_FALSE(p.next);
    EXPECT_NEAR(p.point->x_m, x, 0.005 + 1e-6);
    EXPECT_NEAR(p.point->y_m, y, 0.005 + 1e-6);
  }
  const ParsedMessage limit = ParseMessage(FormatEndpoint(-1e6, 1e6));
  ASSERT_TRUE(limit.point);
  EXPECT_EQ(limit.point->x_m, -1e6);
  EXPECT_EQ(limit.point->y_m, 1e6);
}

TEST(Endpoint, MalformedPointsAreUnknownAndRefused) {
  for (const char* text : {"ENDPOINT", "ENDPOINT 1.00", "ENDPOINT 1.00 2.00 3.00",
                           "ENDPOINT 1.00 r6", "ENDPOINT 1e2 0", "ENDPOINT nan 0",
                           "ENDPOINT 0 1000000.01", "ENDPOINT -1000001 0", "ENDPOINT  1 2",
                           "ENDPOINT 1 2 ", "endpoint 1 2", "ENDPOINT +1 2"}) {
    EXPECT_TRUE(IsUnknown(text)) << text;
  }
  EXPECT_EQ(ParseMessage("ENDPOINT -3 007.5").type, MessageType::kEndpoint);
  EXPECT_THROW(FormatEndpoint(kNaN, 0), std::invalid_argument);
  EXPECT_THROW(FormatEndpoint(0, kInf), std::invalid_argument);
  EXPECT_THROW(FormatEndpoint(1e6 + 1, 0), std::invalid_argument);
  EXPECT_THROW(FormatMessage(MessageType::kEndpoint, 1.0), std::invalid_argument);
  EXPECT_THROW(FormatMessage(MessageType::kEndpoint), std::invalid_argument);
  // Only ENDPOINT carries a point.
  EXPECT_FALSE(ParseMessage("READY 3.00").point);
  EXPECT_FALSE(ParseMessage("WATCHING 3 r6").point);
}

TEST(MakeMessage, KeepsTheFieldsAndRefusesLongText) {
  const RobotMessage m = MakeMessage("r4", "WATCHING 3", 123456789, 42);
  EXPECT_EQ(m.sender, "r4");
  EXPECT_EQ(m.text, "WATCHING 3");
  EXPECT_EQ(m.stamp_ns, 123456789);
  EXPECT_EQ(m.number, 42u);
  EXPECT_NO_THROW(MakeMessage("r4", std::string(kMaxTextLength, 'x'), 0, 1));
  EXPECT_THROW(MakeMessage("r4", std::string(kMaxTextLength + 1, 'x'), 0, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::protocol

namespace overwatch::protocol {

TEST(HandOff, WatchingAndStoppedNameTheNextMover) {
  EXPECT_EQ(FormatHandOff(MessageType::kWatching, 3, "r6"), "WATCHING 3 r6");
  EXPECT_EQ(FormatHandOff(MessageType::kStopped, 0, "a_9"), "STOPPED 0 a_9");
  for (const char* text : {"WATCHING 3 r6", "STOPPED 12 bravo_2", "WATCHING 007 r6"}) {
    const ParsedMessage parsed = ParseMessage(text);
    EXPECT_NE(parsed.type, MessageType::kUnknown) << text;
    ASSERT_TRUE(parsed.next.has_value()) << text;
    ASSERT_TRUE(parsed.argument.has_value()) << text;
  }
  EXPECT_EQ(*ParseMessage("WATCHING 007 r6").argument, 7.0);
  EXPECT_EQ(*ParseMessage("STOPPED 12 bravo_2").next, "bravo_2");
  // The two-robot forms still parse, without a next.
  EXPECT_FALSE(ParseMessage("WATCHING 3").next.has_value());
  EXPECT_FALSE(ParseMessage("STOPPED").next.has_value());
}

TEST(HandOff, BadNamesAndTurnsAreUnknownAndRefused) {
  for (const char* text : {"WATCHING 3 R6", "WATCHING 3 6r", "WATCHING 3 r-6", "WATCHING x r6",
                           "WATCHING 3 abcdefghijklmnopq", "STOPPED 1000001 r6", "WATCHING -1 r6",
                           "WATCHING 3 _r"}) {
    EXPECT_TRUE(IsUnknown(text)) << text;
  }
  EXPECT_FALSE(IsUnknown("WATCHING 3 abcdefghijklmnop"));  // 16 characters: the longest name
  EXPECT_THROW(FormatHandOff(MessageType::kMoving, 1, "r6"), std::invalid_argument);
  EXPECT_THROW(FormatHandOff(MessageType::kWatching, -1, "r6"), std::invalid_argument);
  EXPECT_THROW(FormatHandOff(MessageType::kWatching, 1000001, "r6"), std::invalid_argument);
  EXPECT_THROW(FormatHandOff(MessageType::kWatching, 1, "R6"), std::invalid_argument);
  EXPECT_THROW(FormatHandOff(MessageType::kWatching, 1, ""), std::invalid_argument);
}

TEST(IsRobotName, FollowsTheGrammar) {
  for (const char* name : {"r4", "a", "alpha_1", "abcdefghijklmnop"}) EXPECT_TRUE(IsRobotName(name));
  for (const char* name : {"", "4r", "R4", "r 4", "r-4", "abcdefghijklmnopq", "_a", "r4\n"}) {
    EXPECT_FALSE(IsRobotName(name)) << name;
  }
}

}  // namespace overwatch::protocol
