// 640x480 RGB frames across vendors, best-effort (the images profile) and reliable.
#include <gtest/gtest.h>

#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/topics.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

void ExpectFramesDelivered(Vendor from, Vendor to, Reliability reliability, int domain) {
  Participant camera(Options(from, domain, "camera"));
  Participant behavior(Options(to, domain, "behavior"));
  const std::string topic = topics::CameraImage("r4", topics::CameraSide::kLeft);
  const QosProfile qos = QosProfile::Images().WithReliability(reliability);
  Reader<msgs::Image> reader(behavior, topic, qos);
  Writer<msgs::Image> writer(camera, topic, qos);
  std::mt19937 rng(domain);
  const std::vector<msgs::Image> sent{MakeImage(rng, 640, 480), MakeImage(rng, 640, 480)};
  const auto received = Exchange(writer, reader, sent, reliability);
  ASSERT_EQ(received.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_TRUE(received[i] == sent[i]) << "frame " << i;
    const auto rgb = ToRgbMat(received[i]);
    ASSERT_TRUE(rgb.has_value());
    EXPECT_EQ(rgb->size(), cv::Size(640, 480));
  }
}

TEST(Image640x480, BestEffortFastDdsToCyclone) {
  ExpectFramesDelivered(Vendor::kFastDds, Vendor::kCycloneDds, Reliability::kBestEffort,
                        kImageBestEffortFastToCyclone);
}
TEST(Image640x480, BestEffortCycloneToFastDds) {
  ExpectFramesDelivered(Vendor::kCycloneDds, Vendor::kFastDds, Reliability::kBestEffort,
                        kImageBestEffortCycloneToFast);
}
TEST(Image640x480, ReliableFastDdsToCyclone) {
  ExpectFramesDelivered(Vendor::kFastDds, Vendor::kCycloneDds, Reliability::kReliable,
                        kImageReliableFastToCyclone);
}
TEST(Image640x480, ReliableCycloneToFastDds) {
  ExpectFramesDelivered(Vendor::kCycloneDds, Vendor::kFastDds, Reliability::kReliable,
                        kImageReliableCycloneToFast);
}

}  // namespace
}  // namespace overwatch::dds::test
