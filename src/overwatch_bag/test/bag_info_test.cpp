// `bag info`: counts, times, compression, index state, and a cut file.
#include <gtest/gtest.h>

#include "bag_test_support.hpp"
#include "overwatch/bag/bag_info.hpp"

namespace overwatch::bag::test {
namespace {

TEST(BagInfo, DescribesTopicsTimesAndCompression) {
  TempDir dir;
  McapWriterOptions options;
  options.compression = Compression::kLz4;
  options.chunk_size = 4096;
  const auto bag = WriteSampleBag(dir / "m.mcap", options, 90);
  const BagInfo info = DescribeBagFile(dir / "m.mcap");
  EXPECT_EQ(info.file, "m.mcap");
  EXPECT_EQ(info.message_count, 90u);
  EXPECT_EQ(info.compressions, std::set<std::string>{"lz4"});
  EXPECT_TRUE(info.indexed);
  ASSERT_EQ(info.topics.size(), 3u);
  EXPECT_EQ(info.topics[0].topic, "/r4/cmd_vel");
  EXPECT_EQ(info.topics[0].type, "geometry_msgs/msg/Twist");
  EXPECT_EQ(info.topics[0].message_count, 30u);
  EXPECT_EQ(info.ros_distro, "humble");
  const auto sorted = InLogTimeOrder(bag.messages);
  EXPECT_EQ(info.start_time, sorted.front().log_time);
  EXPECT_EQ(info.duration_ns(), sorted.back().log_time - sorted.front().log_time);

  const std::string text = FormatBagInfo(info);
  EXPECT_NE(text.find("Messages:          90\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Topic information: Topic: /r4/cmd_vel | Type: geometry_msgs/msg/Twist | "
                      "Count: 30 | Serialization Format: cdr\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("Index:             summary (indexed: seekable)"), std::string::npos);
  EXPECT_NE(text.find("(compression: lz4)"), std::string::npos);
}

TEST(BagInfo, ACutFileSaysWhereItWasCut) {
  TempDir dir;
  McapWriterOptions options;
  options.chunk_size = 4096;
  WriteSampleBag(dir / "m.mcap", options, 90);
  Bytes bytes = ReadFileBytes(dir / "m.mcap");
  bytes.resize(bytes.size() * 2 / 3);
  WriteFileBytes(dir / "cut.mcap", bytes);
  const BagInfo info = DescribeBagFile(dir / "cut.mcap");
  EXPECT_FALSE(info.indexed);
  ASSERT_TRUE(info.truncation);
  EXPECT_GT(info.message_count, 20u);
  EXPECT_LT(info.message_count, 90u);
  const std::string text = FormatBagInfo(info);
  EXPECT_NE(text.find("none: rebuilt by a linear scan; file cut at byte " +
                      std::to_string(info.truncation->offset)),
            std::string::npos) << text;
}

TEST(BagInfo, FormatsTimesAndSizes) {
  EXPECT_EQ(FormatTimestamp(1'700'000'000'123'456'789ull),
            "2023-11-14 22:13:20.123456789 UTC (1700000000.123456789)");
  EXPECT_EQ(FormatSize(512), "512 B");
  EXPECT_EQ(FormatSize(3 * 1024 * 1024 / 2), "1.5 MiB");
}

}  // namespace
}  // namespace overwatch::bag::test
