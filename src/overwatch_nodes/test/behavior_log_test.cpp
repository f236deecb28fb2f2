// The behavior node's log (behavior_log.hpp): what is written reads back, a node killed
// mid-line leaves a usable log, a bad line in the middle is named.
#include "overwatch/nodes/report/behavior_log.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "temp_dir.hpp"

namespace overwatch::nodes::report {
namespace {

using behavior::State;

TEST(BehaviorLog, RoundTripsEveryRecordAndTheTextOfAnyMessage) {
  testing::TempDir dir;
  {
    BehaviorLogWriter w(dir / "b.jsonl");
    w.Tick({0.05, State::kBoundForward, {0.3, -0.1}});
    w.Sent(0.05, protocol::MakeMessage("r4", "MOVING 2", 50000000, 3));
    protocol::RobotMessage odd;
    odd.sender = "r5";
    odd.text = std::string("\"}\n\xff\x01 junk \xc3\xa9");  // quote, newline, bad byte, é
    odd.number = 9;
    w.Received(0.10, odd);
    w.End(0.15, EndReason::kCompanionLost);
  }
  const BehaviorLog log = ReadBehaviorLog(dir / "b.jsonl");
  ASSERT_EQ(log.ticks.size(), 1u);
  EXPECT_EQ(log.ticks[0].state, State::kBoundForward);
  EXPECT_DOUBLE_EQ(log.ticks[0].cmd.angular_radps, -0.1);
  ASSERT_EQ(log.sent.size(), 1u);
  EXPECT_EQ(log.sent[0].message.text, "MOVING 2");
  EXPECT_EQ(log.sent[0].message.number, 3u);
  ASSERT_EQ(log.received.size(), 1u);
  EXPECT_EQ(log.received[0].message.sender, "r5");
  EXPECT_EQ(log.received[0].message.number, 9u);
  // The text comes back byte for byte, except the byte that is not UTF-8, which is replaced by
  // U+FFFD (JSON carries only Unicode); the newline inside it did not split the record.
  EXPECT_EQ(log.received[0].message.text, std::string("\"}\n\xef\xbf\xbd\x01 junk \xc3\xa9"));
  std::ifstream in(dir / "b.jsonl");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 4);  // tick, sent, received, end
  EXPECT_EQ(log.end, EndReason::kCompanionLost);
  EXPECT_DOUBLE_EQ(log.end_t_s, 0.15);
}

TEST(BehaviorLog, AHalfWrittenLastLineIsIgnoredButABadMiddleLineIsNamed) {
  testing::TempDir dir;
  {
    BehaviorLogWriter w(dir / "b.jsonl");
    w.Tick({0.05, State::kWatch, {}});
  }
  std::ofstream(dir / "b.jsonl", std::ios::app) << R"({"t":0.1,"sta)";
  EXPECT_EQ(ReadBehaviorLog(dir / "b.jsonl").ticks.size(), 1u);
  std::ofstream(dir / "b.jsonl", std::ios::app) << "\n" << R"({"t":0.2,"state":"WATCH","v":0,"w":0})" << "\n";
  try {
    ReadBehaviorLog(dir / "b.jsonl");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
}

// The cover choice record (one per bound's scan) reads back as the object written, and a log
// with one is still read by the report (an unknown record would fail it).
TEST(BehaviorLog, CoverChoiceRecordsReadBack) {
  testing::TempDir dir;
  behavior::CoverChoiceTrace trace;
  trace.self = {1.0, 2.0};
  behavior::TracedWall wall;
  wall.verdict = behavior::CoverVerdict::kPathBlocked;
  wall.blocked_by = 0;
  trace.walls.push_back(wall);
  {
    BehaviorLogWriter w(dir / "b.jsonl");
    w.Tick({0.05, State::kBoundForward, {}});
    w.CoverChoice(0.10, behavior::ToJson(trace));
  }
  const BehaviorLog log = ReadBehaviorLog(dir / "b.jsonl");
  EXPECT_EQ(log.ticks.size(), 1u);
  ASSERT_EQ(log.cover_choices.size(), 1u);
  EXPECT_DOUBLE_EQ(log.cover_choices[0].t_s, 0.10);
  EXPECT_NE(log.cover_choices[0].json.find("\"verdict\":\"PATH_BLOCKED\""), std::string::npos)
      << log.cover_choices[0].json;
  EXPECT_NE(log.cover_choices[0].json.find("\"self\":[1,2]"), std::string::npos)
      << log.cover_choices[0].json;
}

TEST(BehaviorLog, NamesParseBack) {
  for (auto r : {EndReason::kMissionDone, EndReason::kCompanionLost, EndReason::kTimedOut,
                 EndReason::kSensorsLost, EndReason::kShutdown}) {
    EXPECT_EQ(ParseEndReason(to_string(r)), r);
  }
  EXPECT_EQ(ParseState("BOUND_FORWARD"), State::kBoundForward);
  EXPECT_EQ(ParseState("bound"), std::nullopt);
}

}  // namespace
}  // namespace overwatch::nodes::report
