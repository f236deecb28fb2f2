// The generated Fast DDS glue of both IDLs, without a participant: every struct survives
// ToWire/FromWire, every topic type also through the fastddsgen CDR serializer, a reused wire
// object (as a writer keeps one) holds only the last sample, and bounds are enforced.
#include <cstring>
#include <type_traits>
#include <utility>

#include <fastcdr/exceptions/BadParamException.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "fastdds_checked_type.hpp"
#include "generated_types.hpp"
#include "overwatch/msgs/fastdds_glue.hpp"
#include "overwatch/test_msgs/fastdds_glue.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

using fastdds::Binding;
using fastdds::CheckedPubSub;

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

// Found by the dds_wire fuzz target: fastddsgen's deserialize let Fast CDR's BadParamException
// out (a bad encapsulation, a boolean of 2), and with it DataReader::take. The type the readers
// register refuses such a payload instead.
TEST(FastDdsCdr, APayloadFastCdrRejectsIsRefusedNotThrown) {
  using B = Binding<msgs::PanTiltState>;
  B::Wire wire;
  B::ToWire(msgs::PanTiltState{{}, 0.5, 0.25, true}, wire);
  typename B::PubSub plain;
  eprosima::fastrtps::rtps::SerializedPayload_t good(plain.getSerializedSizeProvider(&wire)());
  ASSERT_TRUE(plain.serialize(&wire, &good));
  CheckedPubSub<B::PubSub> checked;
  B::Wire out;
  ASSERT_TRUE(checked.deserialize(&good, &out));
  EXPECT_TRUE(out.moving());

  eprosima::fastrtps::rtps::SerializedPayload_t bad_bool(good.max_size);
  bad_bool.length = good.length;
  std::memcpy(bad_bool.data, good.data, good.length);
  bad_bool.data[good.length - 1] = 2;  // moving, the last byte
  EXPECT_THROW(plain.deserialize(&bad_bool, &out), eprosima::fastcdr::exception::BadParamException);
  EXPECT_FALSE(checked.deserialize(&bad_bool, &out));

  eprosima::fastrtps::rtps::SerializedPayload_t bad_header(good.max_size);
  bad_header.length = good.length;
  std::memcpy(bad_header.data, good.data, good.length);
  bad_header.data[1] = 0x07;  // neither CDR_BE nor CDR_LE
  EXPECT_FALSE(checked.deserialize(&bad_header, &out));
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
