// The test IDL's types (test/idl: every kind of field) published on one vendor and taken on the
// other, both directions, with generated samples: every field arrives. No code in overwatch_dds
// names these types: their structs, conversions, bindings and samples are generated from the
// IDL and their entities instantiated from the backends' templates (test_types_*.cpp), so a
// field added to the IDL reaches both vendors with no hand edit.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "overwatch/dds/errors.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "test_support.hpp"
#include "test_types.hpp"

namespace overwatch::dds::test {
namespace {

template <class T>
void ExpectExchanged(Vendor from, Vendor to, int domain, const std::string& topic) {
  Participant publisher(Options(from, domain, "test_idl_pub"));
  Participant subscriber(Options(to, domain, "test_idl_sub"));
  const QosProfile qos = QosProfile::Map().WithHistory(History::kKeepLast, 3);  // reliable
  Reader<T> reader(subscriber, topic, qos);
  Writer<T> writer(publisher, topic, qos);
  std::mt19937 rng(4321 + domain);
  const std::vector<T> sent{MakeSample<T>(rng), MakeSample<T>(rng), MakeSample<T>(rng)};
  const std::vector<T> received = Exchange(writer, reader, sent, qos.reliability);
  ASSERT_EQ(received.size(), sent.size()) << topic << " domain " << domain;
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_TRUE(received[i] == sent[i]) << topic << " sample " << i;
  }
}

TEST(TestIdl, FastDdsToCycloneCarriesEveryField) {
  ExpectExchanged<test_msgs::Everything>(Vendor::kFastDds, Vendor::kCycloneDds,
                                         kTestIdlFastToCyclone, "rt/test/everything");
  ExpectExchanged<test_msgs::Small>(Vendor::kFastDds, Vendor::kCycloneDds, kTestIdlFastToCyclone,
                                    "rt/test/small");
}

TEST(TestIdl, CycloneToFastDdsCarriesEveryField) {
  ExpectExchanged<test_msgs::Everything>(Vendor::kCycloneDds, Vendor::kFastDds,
                                         kTestIdlCycloneToFast, "rt/test/everything");
  ExpectExchanged<test_msgs::Small>(Vendor::kCycloneDds, Vendor::kFastDds, kTestIdlCycloneToFast,
                                    "rt/test/small");
}

class TestIdlBounds : public ::testing::TestWithParam<Vendor> {};

TEST_P(TestIdlBounds, OverBoundStringsAndSequencesAreRejectedBeforeSending) {
  const int domain =
      GetParam() == Vendor::kFastDds ? kTestIdlBoundsFast : kTestIdlBoundsCyclone;
  Participant participant(Options(GetParam(), domain, "test_idl_bounds"));
  Writer<test_msgs::Everything> writer(participant, "rt/test/everything", QosProfile::SensorData());
  std::mt19937 rng(99);
  const auto good = MakeSample<test_msgs::Everything>(rng);
  EXPECT_NO_THROW(writer.Write(good));
  auto text = good;
  text.bounded_text.append(1, 'x');
  EXPECT_THROW(writer.Write(text), InvalidSampleError);
  auto shorts = good;
  shorts.bounded_shorts.assign(test_msgs::Everything::kBoundedShortsMaxSize + 1, 7);
  EXPECT_THROW(writer.Write(shorts), InvalidSampleError);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, TestIdlBounds,
                         ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace overwatch::dds::test
