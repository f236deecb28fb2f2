// The generated Fast DDS glue of both IDLs, without a participant: every struct survives
// ToWire/FromWire, every topic type also through the fastddsgen CDR serializer, a reused wire
// object (as a writer keeps one) holds only the last sample, and bounds are enforced.
#include <type_traits>
#include <utility>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "generated_types.hpp"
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
  ExpectBoundsEnforced([](const auto& sample) {
    using T = std::decay_t<decltype(sample)>;
    typename Binding<T>::Wire wire;
    Binding<T>::ToWire(sample, wire);
  });
}

}  // namespace
}  // namespace overwatch::dds::test
