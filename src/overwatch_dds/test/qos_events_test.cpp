// Status events with real participants: incompatible QoS reported on both sides, a missed
// deadline on the commands topic, liveliness changes, late joiners on the map.
#include <gtest/gtest.h>

#include "overwatch/dds/topics.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

constexpr Vendor kFast = Vendor::kFastDds;
constexpr Vendor kCyclone = Vendor::kCycloneDds;

// A best-effort writer and a reliable reader never match; both sides say why.
void ExpectIncompatibleQosOnBothSides(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  Participant wp(Options(writer_vendor, domain, "mismatch_writer"));
  Participant rp(Options(reader_vendor, domain, "mismatch_reader"));
  int writer_callbacks = 0;
  EventCallbacks on_writer;
  on_writer.on_incompatible_qos = [&](const IncompatibleQosEvent& e) {
    EXPECT_EQ(e.topic, "rt/r4/message");
    EXPECT_EQ(e.side, EntityKind::kWriter);
    ++writer_callbacks;
  };
  const QosProfile best_effort = QosProfile::Messages();
  Writer<msgs::RobotMessage> writer(wp, topics::Message("r4"), best_effort, on_writer);
  Reader<msgs::RobotMessage> reader(rp, topics::Message("r4"),
                                    best_effort.WithReliability(Reliability::kReliable));
  const auto incompatible = [](const EventCounts& c) { return c.incompatible_qos_total >= 1; };
  ASSERT_TRUE(writer.events().WaitFor(incompatible, kMatchTimeout));
  ASSERT_TRUE(reader.events().WaitFor(incompatible, kMatchTimeout));
  EXPECT_EQ(writer.events().counts().last_incompatible_policy, QosPolicy::kReliability);
  EXPECT_EQ(reader.events().counts().last_incompatible_policy, QosPolicy::kReliability);
  EXPECT_EQ(writer.events().counts().matched, 0);
  EXPECT_EQ(reader.events().counts().matched, 0);
  EXPECT_GE(writer_callbacks, 1);
}

TEST(QosMismatch, FastDdsBothSides) {
  ExpectIncompatibleQosOnBothSides(kFast, kFast, kQosMismatchFastFast);
}
TEST(QosMismatch, CycloneBothSides) {
  ExpectIncompatibleQosOnBothSides(kCyclone, kCyclone, kQosMismatchCycloneCyclone);
}
TEST(QosMismatch, FastDdsWriterCycloneReader) {
  ExpectIncompatibleQosOnBothSides(kFast, kCyclone, kQosMismatchFastToCyclone);
}
TEST(QosMismatch, CycloneWriterFastDdsReader) {
  ExpectIncompatibleQosOnBothSides(kCyclone, kFast, kQosMismatchCycloneToFast);
}

// A reader joining after the map was published gets the last map (keep-last 1).
void ExpectLateJoinerGetsLastMap(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  Participant wp(Options(writer_vendor, domain, "map_server"));
  Writer<msgs::OccupancyGrid> writer(wp, std::string(topics::kMap), QosProfile::Map());
  std::mt19937 rng(domain);
  const auto first = MakeSample<msgs::OccupancyGrid>(rng);
  const auto last = MakeSample<msgs::OccupancyGrid>(rng);
  writer.Write(first);
  writer.Write(last);

  Participant rp(Options(reader_vendor, domain, "late_joiner"));
  Reader<msgs::OccupancyGrid> reader(rp, std::string(topics::kMap), QosProfile::Map());
  std::vector<msgs::OccupancyGrid> received;
  const auto deadline = std::chrono::steady_clock::now() + kDataTimeout;
  while (received.empty() && std::chrono::steady_clock::now() < deadline) {
    if (reader.WaitForData(milliseconds(100))) TakeInto(reader, received);
  }
  ASSERT_EQ(received.size(), 1u);
  EXPECT_TRUE(received.front() == last);
}

TEST(LateJoiner, FastDdsGetsTheLastMap) {
  ExpectLateJoinerGetsLastMap(kFast, kFast, kLateJoinerFast);
}
TEST(LateJoiner, CycloneGetsTheLastMap) {
  ExpectLateJoinerGetsLastMap(kCyclone, kCyclone, kLateJoinerCyclone);
}
TEST(LateJoiner, CycloneReaderGetsTheLastMapFromFastDds) {
  ExpectLateJoinerGetsLastMap(kFast, kCyclone, kLateJoinerFastToCyclone);
}
TEST(LateJoiner, FastDdsReaderGetsTheLastMapFromCyclone) {
  ExpectLateJoinerGetsLastMap(kCyclone, kFast, kLateJoinerCycloneToFast);
}

// A command writer that falls silent: the reader (and the writer) report the missed deadline.
void ExpectDeadlineMissedReported(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  Participant wp(Options(writer_vendor, domain, "commander"));
  Participant rp(Options(reader_vendor, domain, "base"));
  const QosProfile commands = QosProfile::Commands(milliseconds(100));
  int reader_callbacks = 0;
  EventCallbacks on_reader;
  on_reader.on_deadline_missed = [&](const EventCounts&) { ++reader_callbacks; };
  Reader<msgs::Twist> reader(rp, topics::CmdVel("r4"), commands, on_reader);
  Writer<msgs::Twist> writer(wp, topics::CmdVel("r4"), commands);
  ASSERT_TRUE(writer.WaitForReaders(1, kMatchTimeout));
  ASSERT_TRUE(reader.WaitForWriters(1, kMatchTimeout));
  // The deadline runs per instance from its first sample: get one through, then fall silent.
  std::vector<msgs::Twist> received;
  ASSERT_TRUE(WriteUntilReceived(writer, reader, msgs::Twist{{0.3, 0, 0}, {0, 0, 0.1}}, received,
                                 std::chrono::steady_clock::now() + kDataTimeout));
  const auto missed = [](const EventCounts& c) { return c.deadline_missed_total >= 1; };
  EXPECT_TRUE(reader.events().WaitFor(missed, seconds(5)));
  EXPECT_TRUE(writer.events().WaitFor(missed, seconds(5)));
  EXPECT_GE(reader_callbacks, 1);
}

TEST(Deadline, FastDdsReportsAMissedCommandDeadline) {
  ExpectDeadlineMissedReported(kFast, kFast, kDeadlineFast);
}
TEST(Deadline, CycloneReportsAMissedCommandDeadline) {
  ExpectDeadlineMissedReported(kCyclone, kCyclone, kDeadlineCyclone);
}
TEST(Deadline, ReportedAcrossVendors) {
  ExpectDeadlineMissedReported(kFast, kCyclone, kDeadlineCross);
}

// The reader's liveliness view follows its writer: alive when matched, gone when deleted.
void ExpectLivelinessFollowsTheWriter(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  Participant wp(Options(writer_vendor, domain, "live_writer"));
  Participant rp(Options(reader_vendor, domain, "live_reader"));
  const QosProfile qos = QosProfile::Commands();
  ASSERT_TRUE(qos.liveliness_lease.has_value());
  Reader<msgs::Twist> reader(rp, topics::CmdVel("r4"), qos);
  {
    Writer<msgs::Twist> writer(wp, topics::CmdVel("r4"), qos);
    EXPECT_TRUE(reader.events().WaitFor([](const EventCounts& c) { return c.alive_writers == 1; },
                                        kMatchTimeout));
  }
  EXPECT_TRUE(reader.events().WaitFor([](const EventCounts& c) { return c.alive_writers == 0; },
                                      kMatchTimeout));
  EXPECT_GE(reader.events().counts().liveliness_changes, 2);
}

TEST(Liveliness, FastDdsReaderSeesWriterComeAndGo) {
  ExpectLivelinessFollowsTheWriter(kFast, kFast, kLivelinessFast);
}
TEST(Liveliness, CycloneReaderSeesWriterComeAndGo) {
  ExpectLivelinessFollowsTheWriter(kCyclone, kCyclone, kLivelinessCyclone);
}
TEST(Liveliness, CycloneReaderSeesFastDdsWriterComeAndGo) {
  ExpectLivelinessFollowsTheWriter(kFast, kCyclone, kLivelinessFastToCyclone);
}
TEST(Liveliness, FastDdsReaderSeesCycloneWriterComeAndGo) {
  ExpectLivelinessFollowsTheWriter(kCyclone, kFast, kLivelinessCycloneToFast);
}

}  // namespace
}  // namespace overwatch::dds::test
