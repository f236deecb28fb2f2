// Bad, truncated and lying MCAP input: one McapError (one line, naming a byte offset), never a
// crash, a hang or another exception. The fuzzing task runs libFuzzer on ParseFrom later; these
// are its seeds in spirit.
#include <random>

#include <gtest/gtest.h>

#include "bag_test_support.hpp"
#include "records.hpp"

namespace overwatch::bag::test {
namespace {

// Reads everything the reader offers; returns the error text, or "" when the input was fine.
std::string TryReadAll(const Bytes& bytes) {
  try {
    const McapReader reader = McapReader::ParseFrom(bytes);
    ReadAll(reader);
    reader.ReadMetadata();
    return "";
  } catch (const McapError& e) {
    return e.what();
  }
}

Bytes SampleBytes(Compression c, int count = 60) {
  TempDir dir;
  McapWriterOptions options;
  options.compression = c;
  options.chunk_size = 2048;
  WriteSampleBag(dir / "s.mcap", options, count);
  return ReadFileBytes(dir / "s.mcap");
}

Bytes File(std::initializer_list<Bytes> records) {
  Bytes out(kMagic.begin(), kMagic.end());
  for (const auto& r : records) out.insert(out.end(), r.begin(), r.end());
  return out;
}

Bytes HeaderRecord() {
  Bytes b;
  detail::EncodeHeader(b, Header{"ros2", "test"});
  return b;
}

TEST(McapBadInput, NamedErrorsForObviouslyBadFiles) {
  EXPECT_NE(TryReadAll({}).find("not an MCAP file"), std::string::npos);
  EXPECT_NE(TryReadAll({'h', 'e', 'l', 'l', 'o'}).find("not an MCAP file"), std::string::npos);
  EXPECT_NE(TryReadAll(File({})).find("truncated"), std::string::npos);
  Bytes channel;
  detail::EncodeChannel(channel, Channel{1, 0, "/t", "cdr", {}});
  EXPECT_NE(TryReadAll(File({channel})).find("first record is not a Header"), std::string::npos);
  Bytes message;
  const std::uint8_t payload[] = {0, 1, 0, 0};
  detail::EncodeMessage(message, 7, 0, 1, 1, payload, 4);
  EXPECT_NE(TryReadAll(File({HeaderRecord(), message})).find("unknown channel 7"), std::string::npos);
}

TEST(McapBadInput, UnsupportedCompressionIsNamed) {
  Bytes chunk;
  const std::uint8_t junk[] = {1, 2, 3};
  detail::EncodeChunkPrefix(chunk, 0, 0, 3, 0, "bz2", 3);
  chunk.insert(chunk.end(), junk, junk + 3);
  EXPECT_NE(TryReadAll(File({HeaderRecord(), chunk})).find("unsupported chunk compression \"bz2\""),
            std::string::npos);
}

// Found by the mcap_reader fuzz target: a compression name with a newline made a two-line error.
TEST(McapBadInput, ErrorsQuotingTheFileStayOneLine) {
  Bytes chunk;
  const std::uint8_t junk[] = {1, 2, 3};
  detail::EncodeChunkPrefix(chunk, 0, 0, 3, 0, std::string("l\n\x01\r", 4), 3);
  chunk.insert(chunk.end(), junk, junk + 3);
  const std::string error = TryReadAll(File({HeaderRecord(), chunk}));
  EXPECT_NE(error.find("unsupported chunk compression \"l\\x0a\\x01\\x0d\""), std::string::npos)
      << error;
  EXPECT_EQ(error.find_first_of("\n\r"), std::string::npos) << error;
}

TEST(McapBadInput, AChunkThatLiesAboutItsSizeOrCrc) {
  const Bytes good = SampleBytes(Compression::kZstd);
  const McapReader reader = McapReader::ParseFrom(good);
  const DataBlock& chunk = reader.blocks().front();
  // uncompressed_size is at chunk offset + 9 + 16; claim 1 TiB.
  Bytes huge = good;
  huge[chunk.offset + detail::kRecordPrefix + 16 + 5] = 0x01;
  EXPECT_NE(TryReadAll(huge).find("uncompressed_size"), std::string::npos);
  // Flip a byte of the CRC.
  Bytes crc = good;
  crc[chunk.offset + detail::kRecordPrefix + 24] ^= 0x5A;
  EXPECT_NE(TryReadAll(crc).find("CRC"), std::string::npos);
}

TEST(McapBadInput, SummaryCrcAndLyingIndexes) {
  const Bytes good = SampleBytes(Compression::kLz4);
  const std::size_t footer_at = good.size() - kMagic.size() - detail::kFooterRecord;
  Bytes bad_summary = good;
  bad_summary[footer_at - 20] ^= 0xFF;  // inside the summary offsets
  EXPECT_NE(TryReadAll(bad_summary).find("summary CRC"), std::string::npos);
  // summary_start beyond the footer (CRC of 0: not checked).
  Bytes lying = good;
  for (int i = 0; i < 8; ++i) lying[footer_at + 9 + i] = 0xEE;
  for (int i = 0; i < 4; ++i) lying[footer_at + 9 + 16 + i] = 0;
  EXPECT_NE(TryReadAll(lying).find("summary_start"), std::string::npos);
}

class EveryCompression : public ::testing::TestWithParam<Compression> {};

TEST_P(EveryCompression, EveryTruncationIsReadOrRefusedCleanly) {
  const Bytes good = SampleBytes(GetParam(), 30);
  int recovered = 0;
  for (std::size_t size = 0; size < good.size(); size += 7) {
    Bytes cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(size));
    const std::string error = TryReadAll(cut);
    if (error.empty()) ++recovered;
    // Past the header (profile "ros2", library "overwatch_bag": byte 42) a cut file is always
    // read, as far as it goes.
    if (size >= 42) {
      EXPECT_EQ(error, "") << "cut at " << size;
    }
  }
  EXPECT_GT(recovered, 0);
}

TEST_P(EveryCompression, RandomCorruptionNeverCrashes) {
  const Bytes good = SampleBytes(GetParam(), 30);
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<std::size_t> at(0, good.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  int refused = 0;
  for (int i = 0; i < 400; ++i) {
    Bytes bad = good;
    for (int flips = 0; flips < 1 + i % 4; ++flips) bad[at(rng)] = static_cast<std::uint8_t>(byte(rng));
    if (!TryReadAll(bad).empty()) ++refused;  // any other exception fails the test
  }
  EXPECT_GT(refused, 0);
}

INSTANTIATE_TEST_SUITE_P(Compressions, EveryCompression,
                         ::testing::Values(Compression::kNone, Compression::kZstd, Compression::kLz4),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace overwatch::bag::test
