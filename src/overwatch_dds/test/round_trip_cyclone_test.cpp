// The generated Cyclone DDS glue of both IDLs, without a participant: every struct survives
// ToWire/FromWire; ToWire borrows strings and sequence data from the sample (no copy,
// _release false) and bounds are enforced.
#include <type_traits>

#include <gtest/gtest.h>

#include "generated_types.hpp"
#include "overwatch/msgs/cyclone_glue.hpp"
#include "overwatch/test_msgs/cyclone_glue.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

using cyclone::Binding;

template <class T>
class CycloneGlue : public ::testing::Test {};
TYPED_TEST_SUITE(CycloneGlue, AllStructs, GeneratedTypeNames);

TYPED_TEST(CycloneGlue, ToWireAndBackKeepsEveryMember) {
  std::mt19937 rng(31);
  const TypeParam sample = MakeSample<TypeParam>(rng);
  typename Binding<TypeParam>::Wire wire{};
  cyclone::wire::Scratch scratch;
  Binding<TypeParam>::ToWire(sample, wire, scratch);
  TypeParam back;
  Binding<TypeParam>::FromWire(wire, back);
  EXPECT_TRUE(back == sample);
}

TEST(CycloneGlue, ToWireBorrowsStringsAndSequenceData) {
  std::mt19937 rng(32);
  const msgs::Image image = MakeImage(rng, 64, 48);
  Binding<msgs::Image>::Wire wire{};
  cyclone::wire::Scratch scratch;
  Binding<msgs::Image>::ToWire(image, wire, scratch);
  EXPECT_EQ(wire.data._buffer, image.data.data());  // the pixels are not copied
  EXPECT_EQ(wire.data._length, image.data.size());
  EXPECT_FALSE(wire.data._release);
  EXPECT_EQ(wire.header.frame_id, image.header.frame_id.c_str());
  EXPECT_EQ(wire.encoding, image.encoding.c_str());

  const auto everything = MakeSample<test_msgs::Everything>(rng);
  Binding<test_msgs::Everything>::Wire e{};
  Binding<test_msgs::Everything>::ToWire(everything, e, scratch);
  EXPECT_EQ(e.floats._buffer, everything.floats.data());
  EXPECT_EQ(e.inners._length, everything.inners.size());
  EXPECT_FALSE(e.inners._release);
  EXPECT_EQ(e.inners._buffer[0].label, everything.inners[0].label.c_str());
  EXPECT_EQ(e.words._buffer[0], everything.words[0].c_str());
}

TEST(CycloneGlue, BoundsAreEnforcedNeverTruncated) {
  ExpectBoundsEnforced([](const auto& sample) {
    using T = std::decay_t<decltype(sample)>;
    typename Binding<T>::Wire wire{};
    cyclone::wire::Scratch scratch;
    Binding<T>::ToWire(sample, wire, scratch);
  });
}

}  // namespace
}  // namespace overwatch::dds::test
