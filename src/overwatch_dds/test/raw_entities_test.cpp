// Raw entities with the project's real types, across vendors, both ways:
//   typed Writer<T> (vendor A) -> RawReader (vendor B): the bytes on the wire;
//   those bytes -> RawWriter (vendor B) -> typed Reader<T> (vendor A): the same sample.
#include <gtest/gtest.h>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/topics.hpp"
#include "raw_test_support.hpp"

namespace overwatch::dds::test {
namespace {

constexpr const char* kTwistType = "geometry_msgs::msg::dds_::Twist_";
constexpr const char* kImageType = "sensor_msgs::msg::dds_::Image_";

TEST(RawEntities, FastDdsTypedToCycloneRawAndBack) {
  Participant fast(Options(Vendor::kFastDds, kRawFastToCycloneAndBack, "raw_fast"));
  Participant cyclone(Options(Vendor::kCycloneDds, kRawFastToCycloneAndBack, "raw_cyclone"));
  const QosProfile qos = QosProfile::Commands(std::chrono::seconds(5));
  Writer<msgs::Twist> typed_writer(fast, "rt/raw_test/out", qos);
  RawReader raw_reader(cyclone, "rt/raw_test/out", kTwistType, qos);
  RawWriter raw_writer(cyclone, "rt/raw_test/back", kTwistType, qos);
  Reader<msgs::Twist> typed_reader(fast, "rt/raw_test/back", qos);
  ASSERT_TRUE(raw_reader.WaitForWriters(1, kMatchTimeout));
  ASSERT_TRUE(typed_reader.WaitForWriters(1, kMatchTimeout));

  std::mt19937 rng(210);
  const msgs::Twist sample = MakeSample<msgs::Twist>(rng);
  const RawSample wire = WriteUntilRawReceived(typed_writer, raw_reader, sample);
  ASSERT_EQ(wire.data.size(), 4u + 6 * 8) << "CDR header + two Vector3 of three doubles";
  EXPECT_EQ(wire.data[0], 0);
  EXPECT_EQ(wire.data[1], 1);  // CDR little endian
  EXPECT_GT(wire.source_timestamp_ns, 0);

  const auto back = RawWriteUntilReceived(raw_writer, typed_reader, wire.data);
  ASSERT_FALSE(back.empty());
  EXPECT_TRUE(back.front() == sample);

  // A 640x480 frame: Fast DDS sends it in fragments, which Cyclone's raw serdata reassembles
  // from its fragment chain; Cyclone fragments it again on the way back.
  const QosProfile large = QosProfile::Images().WithReliability(Reliability::kReliable);
  Writer<msgs::Image> image_writer(fast, "rt/raw_test/image_out", large);
  RawReader image_raw_reader(cyclone, "rt/raw_test/image_out", kImageType, large);
  RawWriter image_raw_writer(cyclone, "rt/raw_test/image_back", kImageType, large);
  Reader<msgs::Image> image_reader(fast, "rt/raw_test/image_back", large);
  ASSERT_TRUE(image_raw_reader.WaitForWriters(1, kMatchTimeout));
  ASSERT_TRUE(image_reader.WaitForWriters(1, kMatchTimeout));
  const msgs::Image frame = MakeImage(rng, 640, 480);
  const RawSample frame_wire = WriteUntilRawReceived(image_writer, image_raw_reader, frame);
  ASSERT_GT(frame_wire.data.size(), 640u * 480 * 3);
  const auto frame_back = RawWriteUntilReceived(image_raw_writer, image_reader, frame_wire.data);
  ASSERT_FALSE(frame_back.empty());
  EXPECT_TRUE(frame_back.front() == frame);

  // Fast DDS keeps one type per name in a participant: the typed one came first.
  EXPECT_THROW(RawReader(fast, "rt/raw_test/out", kTwistType, qos), EntityError);
  // Not CDR: refused before anything is sent.
  EXPECT_THROW(raw_writer.Write(std::vector<std::uint8_t>{0, 1, 0}), InvalidSampleError);
  EXPECT_THROW(raw_writer.Write(std::vector<std::uint8_t>{0, 2, 0, 0, 1}), InvalidSampleError);
}

TEST(RawEntities, CycloneTypedToFastDdsRawAndBack) {
  Participant fast(Options(Vendor::kFastDds, kRawCycloneToFastAndBack, "raw_fast"));
  Participant cyclone(Options(Vendor::kCycloneDds, kRawCycloneToFastAndBack, "raw_cyclone"));
  const QosProfile qos = QosProfile::Map();  // reliable, transient local: one-shot data arrives
  Writer<msgs::Image> typed_writer(cyclone, "rt/raw_test/out", qos);
  RawReader raw_reader(fast, "rt/raw_test/out", kImageType, qos);
  RawWriter raw_writer(fast, "rt/raw_test/back", kImageType, qos);
  Reader<msgs::Image> typed_reader(cyclone, "rt/raw_test/back", qos);
  ASSERT_TRUE(raw_reader.WaitForWriters(1, kMatchTimeout));
  ASSERT_TRUE(typed_reader.WaitForWriters(1, kMatchTimeout));

  std::mt19937 rng(211);
  const msgs::Image sample = MakeImage(rng, 64, 48);
  const RawSample wire = WriteUntilRawReceived(typed_writer, raw_reader, sample);
  ASSERT_GT(wire.data.size(), 64u * 48 * 3);
  const auto back = RawWriteUntilReceived(raw_writer, typed_reader, wire.data);
  ASSERT_FALSE(back.empty());
  EXPECT_TRUE(back.front() == sample);
}

}  // namespace
}  // namespace overwatch::dds::test
