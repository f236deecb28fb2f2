// Writer/Reader contracts that need a participant but no second party.
#include <gtest/gtest.h>

#include "overwatch/dds/errors.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

class EntityTest : public ::testing::TestWithParam<Vendor> {
 protected:
  int Domain(int base) const { return base + (GetParam() == Vendor::kCycloneDds ? 1 : 0); }
};

TEST_P(EntityTest, OverlongBoundedStringIsRejectedBeforeSending) {
  Participant participant(Options(GetParam(), Domain(kEntityInvalidSample), "invalid_sample"));
  Writer<msgs::RobotMessage> writer(participant, "rt/r4/message", QosProfile::Messages());
  EXPECT_NO_THROW(writer.Write({"r4", std::string(80, 'x'), 0, 1}));
  EXPECT_THROW(writer.Write({"r4", std::string(81, 'x'), 0, 2}), InvalidSampleError);
  EXPECT_THROW(writer.Write({std::string(33, 'r'), "READY", 0, 3}), InvalidSampleError);
}

TEST_P(EntityTest, OneTopicNameCannotCarryTwoTypes) {
  Participant participant(Options(GetParam(), Domain(kEntityTypeClash), "type_clash"));
  Writer<msgs::RobotMessage> writer(participant, "rt/r4/thing", QosProfile::Messages());
  EXPECT_THROW(Writer<msgs::Twist>(participant, "rt/r4/thing", QosProfile::Commands()),
               EntityError);
  // The same type again is fine: several entities share one topic.
  EXPECT_NO_THROW(Reader<msgs::RobotMessage>(participant, "rt/r4/thing", QosProfile::Messages()));
}

TEST_P(EntityTest, InvalidQosIsRejectedAtConstruction) {
  Participant participant(Options(GetParam(), Domain(kEntityInvalidQos), "bad_qos"));
  EXPECT_THROW(Writer<msgs::Twist>(participant, "rt/r4/cmd_vel", QosProfile::Commands(Duration(0))),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, EntityTest,
                         ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace overwatch::dds::test
