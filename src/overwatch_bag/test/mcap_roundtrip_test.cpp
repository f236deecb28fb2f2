// Files overwatch_bag writes, read back by overwatch_bag: every compression, ordering,
// filters, summary structure, metadata, and a recorder killed mid-recording.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "bag_test_support.hpp"
#include "records.hpp"

namespace overwatch::bag::test {
namespace {

McapWriterOptions Options(Compression c, std::size_t chunk_size = 16 * 1024) {
  McapWriterOptions o;
  o.compression = c;
  o.chunk_size = chunk_size;
  return o;
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EveryMessageComesBackInLogTimeOrderFromTheIndex) {
  TempDir dir;
  const auto written = WriteSampleBag(dir / "a.mcap", Options(GetParam()), 400);
  const McapReader reader = McapReader::Open(dir / "a.mcap");
  EXPECT_TRUE(reader.indexed());
  EXPECT_FALSE(reader.truncation());
  EXPECT_EQ(reader.header().profile, "ros2");
  EXPECT_EQ(reader.statistics().message_count, 400u);
  EXPECT_GT(reader.statistics().chunk_count, 10u);
  EXPECT_EQ(reader.statistics().chunk_count, reader.blocks().size());
  for (const auto& block : reader.blocks()) EXPECT_EQ(block.compression, WireName(GetParam()));
  EXPECT_EQ(reader.schemas().size(), 2u);  // two topics share geometry_msgs/msg/Twist
  ASSERT_EQ(reader.channels().size(), 3u);
  EXPECT_EQ(ReadAll(reader), InLogTimeOrder(written.messages));
}

TEST_P(RoundTrip, TheLinearScanFindsWhatTheIndexFinds) {
  TempDir dir;
  WriteSampleBag(dir / "a.mcap", Options(GetParam()), 300);
  const McapReader indexed = McapReader::Open(dir / "a.mcap");
  // Zero the footer's summary_start: the reader must scan.
  Bytes bytes = ReadFileBytes(dir / "a.mcap");
  const std::size_t footer = bytes.size() - kMagic.size() - detail::kFooterRecord;
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(footer + detail::kRecordPrefix),
            bytes.begin() + static_cast<std::ptrdiff_t>(footer + detail::kRecordPrefix + 20), 0);
  const McapReader scanned = McapReader::ParseFrom(bytes);
  EXPECT_FALSE(scanned.indexed());
  EXPECT_FALSE(scanned.truncation());
  EXPECT_EQ(scanned.statistics().message_count, indexed.statistics().message_count);
  EXPECT_EQ(scanned.statistics().channel_message_counts, indexed.statistics().channel_message_counts);
  EXPECT_EQ(scanned.statistics().message_start_time, indexed.statistics().message_start_time);
  EXPECT_EQ(scanned.statistics().message_end_time, indexed.statistics().message_end_time);
  EXPECT_EQ(scanned.statistics().chunk_count, indexed.statistics().chunk_count);
  EXPECT_EQ(ReadAll(scanned), ReadAll(indexed));
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd, Compression::kLz4),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(McapRoundTrip, ChannelAndTimeFiltersSelectExactlyTheirMessages) {
  TempDir dir;
  const auto written = WriteSampleBag(dir / "a.mcap", Options(Compression::kZstd, 4096), 300);
  const McapReader reader = McapReader::Open(dir / "a.mcap");
  ChannelId sonar = 0;
  for (const auto& [id, c] : reader.channels()) {
    if (c.topic == "/r4/sonar") sonar = id;
  }
  const auto all = InLogTimeOrder(written.messages);
  const Timestamp from = all[50].log_time;
  const Timestamp to = all[200].log_time;
  std::vector<WrittenMessage> want;
  for (const auto& m : all) {
    if (m.topic == "/r4/sonar" && m.log_time >= from && m.log_time <= to) want.push_back(m);
  }
  ReadOptions options;
  options.channels = std::set<ChannelId>{sonar};
  options.start_time = from;
  options.end_time = to;
  const auto got = ReadAll(reader, options);
  EXPECT_GT(got.size(), 40u);
  EXPECT_EQ(got, want);
}

TEST(McapRoundTrip, SummaryHasEveryGroupAndTheFooterPointsAtIt) {
  TempDir dir;
  WriteSampleBag(dir / "a.mcap", Options(Compression::kLz4, 4096), 100);
  const Bytes bytes = ReadFileBytes(dir / "a.mcap");
  const std::size_t footer_at = bytes.size() - kMagic.size() - detail::kFooterRecord;
  const Footer footer = detail::ParseFooter(
      detail::ByteReader(bytes.data() + footer_at + detail::kRecordPrefix, 20, footer_at));
  ASSERT_GT(footer.summary_start, 0u);
  ASSERT_GT(footer.summary_offset_start, footer.summary_start);
  // The record before the summary is Data End.
  EXPECT_EQ(bytes[footer.summary_start - 13], static_cast<std::uint8_t>(Opcode::kDataEnd));
  detail::ByteReader offsets(bytes.data() + footer.summary_offset_start,
                             footer_at - footer.summary_offset_start, footer.summary_offset_start);
  std::set<Opcode> groups;
  detail::RecordView record;
  while (detail::NextRecord(offsets, &record)) {
    ASSERT_EQ(record.opcode, static_cast<std::uint8_t>(Opcode::kSummaryOffset));
    const SummaryOffset so = detail::ParseSummaryOffset(record.Content());
    groups.insert(so.group_opcode);
    // The group holds only records of its opcode, back to back.
    detail::ByteReader group(bytes.data() + so.group_start, so.group_length, so.group_start);
    detail::RecordView member;
    int members = 0;
    while (detail::NextRecord(group, &member)) {
      EXPECT_EQ(member.opcode, static_cast<std::uint8_t>(so.group_opcode));
      ++members;
    }
    EXPECT_GT(members, 0);
  }
  EXPECT_EQ(groups, (std::set<Opcode>{Opcode::kSchema, Opcode::kChannel, Opcode::kStatistics,
                                      Opcode::kChunkIndex, Opcode::kMetadataIndex}));
}

// Found by the mcap_roundtrip fuzz target: a later chunk that starts earlier loads first, and
// its message tied in log time with one of the earlier chunk came out first.
TEST(McapRoundTrip, TiesAcrossChunksComeBackInFileOrder) {
  TempDir dir;
  {
    McapWriter writer(dir / "t.mcap", McapWriterOptions{});
    const ChannelId c = writer.AddChannel("/t", "cdr", 0, {});
    const std::uint8_t first[] = {1};
    const std::uint8_t second[] = {2};
    const std::uint8_t early[] = {3};
    writer.Write(c, 1, 50, 50, first, 1);   // chunk 1: starts at 50
    writer.FlushChunk();
    writer.Write(c, 2, 10, 10, early, 1);   // chunk 2: starts at 10, loads first
    writer.Write(c, 3, 50, 50, second, 1);  // ties with chunk 1's message
    writer.Close();
  }
  for (const bool indexed : {true, false}) {
    Bytes bytes = ReadFileBytes(dir / "t.mcap");
    if (!indexed) {  // the footer's summary fields zeroed: the linear scan
      const auto fields = bytes.end() - static_cast<long>(kMagic.size() + 20);
      std::fill(fields, fields + 20, 0);
    }
    const McapReader reader = McapReader::ParseFrom(bytes);
    ASSERT_EQ(reader.indexed(), indexed);
    const auto messages = ReadAll(reader);
    ASSERT_EQ(messages.size(), 3u);
    EXPECT_EQ(messages[0].sequence, 2u);
    EXPECT_EQ(messages[1].sequence, 1u) << "indexed " << indexed;
    EXPECT_EQ(messages[2].sequence, 3u) << "indexed " << indexed;
  }
}

TEST(McapRoundTrip, EmptyBagAndMetadata) {
  TempDir dir;
  {
    McapWriter writer(dir / "e.mcap", McapWriterOptions{});
    writer.AddMetadata(Metadata{"mission", {{"arena", "lab"}, {"seed", "3"}}});
    writer.Close();
  }
  const McapReader reader = McapReader::Open(dir / "e.mcap");
  EXPECT_TRUE(reader.indexed());
  EXPECT_EQ(reader.statistics().message_count, 0u);
  EXPECT_TRUE(ReadAll(reader).empty());
  const auto metadata = reader.ReadMetadata();
  ASSERT_EQ(metadata.size(), 1u);
  EXPECT_EQ(metadata[0].name, "mission");
  EXPECT_EQ(metadata[0].metadata.at("seed"), "3");
}

TEST(McapRoundTrip, AKilledRecorderLeavesItsCompleteChunksReadable) {
  TempDir dir;
  const auto file = dir / "killed.mcap";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) WriteSampleBag(file, Options(Compression::kZstd, 8192), 500, /*close=*/false);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  // Same content, written to completion, tells what the killed file held.
  const auto written = WriteSampleBag(dir / "whole.mcap", Options(Compression::kZstd, 8192), 500);
  const McapReader reader = McapReader::Open(file);
  EXPECT_FALSE(reader.indexed());
  EXPECT_EQ(reader.statistics().message_count, 500u);  // FlushChunk() before the kill
  EXPECT_EQ(ReadAll(reader), InLogTimeOrder(written.messages));
  ASSERT_EQ(reader.ReadMetadata().size(), 1u);  // "rosbag2" is written first, not at Close()

  // Cut it inside its last chunk: the chunks before the cut survive, the reader says where.
  Bytes bytes = ReadFileBytes(file);
  const DataBlock last = reader.blocks().back();
  bytes.resize(static_cast<std::size_t>(last.offset + last.length / 2));
  const McapReader cut = McapReader::ParseFrom(bytes);
  ASSERT_TRUE(cut.truncation());
  EXPECT_EQ(cut.truncation()->offset, last.offset);
  EXPECT_EQ(cut.truncation()->dropped_bytes, last.length / 2);
  EXPECT_EQ(cut.blocks().size(), reader.blocks().size() - 1);
  const auto survivors = ReadAll(cut);
  EXPECT_EQ(survivors.size(), cut.statistics().message_count);
  EXPECT_GT(survivors.size(), 400u);
  EXPECT_LT(survivors.size(), 500u);
}

}  // namespace
}  // namespace overwatch::bag::test
