// The generated Fast DDS glue of both IDLs, without a participant: every struct survives
// ToWire/FromWire, every topic type also through the fastddsgen CDR serializer, a reused wire
// object (as a writer keeps one) holds only the last sample, and bounds are enforced.
#include <string>
#include <utility>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "generated_types.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/msgs/fastdds_glue.hpp"
#include "overwatch/test_msgs/fastdds_glue.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

using fastdds::Binding;

template <class T>
T RoundTrip(const T& sample, typename Binding<T>::Wire& wire) {
  Binding<T>::ToWire(sample, wire);
  T back;
  Binding<T>::FromWire(std::move(wire), back);
  return back;
}

template <class T>
class FastDdsGlue : public ::testing::Test {};
TYPED_TEST_SUITE(FastDdsGlue, AllStructs, GeneratedTypeNames);

TYPED_TEST(FastDdsGlue, ToWireAndBackKeepsEveryMember) {
  std::mt19937 rng(21);
  const TypeParam sample = MakeSample<TypeParam>(rng);
  typename Binding<TypeParam>::Wire wire;
  EXPECT_TRUE(RoundTrip(sample, wire) == sample);
}

TYPED_TEST(FastDdsGlue, AReusedWireObjectHoldsOnlyTheLastSample) {
  std::mt19937 rng(22);
  typename Binding<TypeParam>::Wire wire;
  for (int i = 0; i < 4; ++i) {
    const TypeParam sample = MakeSample<TypeParam>(rng);
    Binding<TypeParam>::ToWire(MakeSample<TypeParam>(rng), wire);
    Binding<TypeParam>::ToWire(sample, wire);
    typename Binding<TypeParam>::Wire copy = wire;
    TypeParam back;
    Binding<TypeParam>::FromWire(std::move(copy), back);
    EXPECT_TRUE(back == sample) << "sample " << i;
  }
}

template <class T>
class FastDdsCdr : public ::testing::Test {};
TYPED_TEST_SUITE(FastDdsCdr, AllTopicTypes, GeneratedTypeNames);

TYPED_TEST(FastDdsCdr, SerializedAndBackKeepsEveryMember) {
  using B = Binding<TypeParam>;
  std::mt19937 rng(23);
  const TypeParam sample = MakeSample<TypeParam>(rng);
  typename B::Wire wire;
  B::ToWire(sample, wire);
  typename B::PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&wire)());
  ASSERT_TRUE(type.serialize(&wire, &payload));
  typename B::Wire decoded;
  ASSERT_TRUE(type.deserialize(&payload, &decoded));
  TypeParam back;
  B::FromWire(std::move(decoded), back);
  EXPECT_TRUE(back == sample);
}

TEST(FastDdsGlue, BoundsAreEnforcedNeverTruncated) {
  std::mt19937 rng(24);
  const auto good = MakeSample<test_msgs::Everything>(rng);
  Binding<test_msgs::Everything>::Wire wire;
  auto text = good;
  text.bounded_text += "x";
  EXPECT_THROW(Binding<test_msgs::Everything>::ToWire(text, wire), InvalidSampleError);
  auto nested = good;
  nested.inner_array[1].tag.assign(9, 't');
  try {
    Binding<test_msgs::Everything>::ToWire(nested, wire);
    ADD_FAILURE() << "no InvalidSampleError";
  } catch (const InvalidSampleError& e) {
    EXPECT_EQ(std::string(e.what()), "Inner.tag: 9 characters, at most 8");
  }
  auto shorts = good;
  shorts.bounded_shorts.assign(6, 1);
  try {
    Binding<test_msgs::Everything>::ToWire(shorts, wire);
    ADD_FAILURE() << "no InvalidSampleError";
  } catch (const InvalidSampleError& e) {
    EXPECT_EQ(std::string(e.what()), "Everything.bounded_shorts: 6 elements, at most 5");
  }
  auto inners = good;
  inners.bounded_inners.resize(4);
  EXPECT_THROW(Binding<test_msgs::Everything>::ToWire(inners, wire), InvalidSampleError);
  msgs::RobotMessage message;
  message.text.assign(81, 'x');
  Binding<msgs::RobotMessage>::Wire message_wire;
  try {
    Binding<msgs::RobotMessage>::ToWire(message, message_wire);
    ADD_FAILURE() << "no InvalidSampleError";
  } catch (const InvalidSampleError& e) {
    EXPECT_EQ(std::string(e.what()), "RobotMessage.text: 81 characters, at most 80");
  }
}

}  // namespace
}  // namespace overwatch::dds::test
