#include "overwatch/nodes/world/wire.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace overwatch::nodes::wire {
namespace {

TEST(Wire, RoundTripsEveryFieldKind) {
  Encoder e;
  e.U8(0xAB);
  e.U32(0xDEADBEEF);
  e.I32(-7);
  e.I64(-1234567890123LL);
  e.F32(1.5f);
  e.F64(-2.25);
  e.F64(std::numeric_limits<double>::infinity());
  e.String("r4");
  const Bytes bytes = e.Take();
  Decoder d(bytes);
  EXPECT_EQ(d.U8(), 0xAB);
  EXPECT_EQ(d.U32(), 0xDEADBEEFu);
  EXPECT_EQ(d.I32(), -7);
  EXPECT_EQ(d.I64(), -1234567890123LL);
  EXPECT_EQ(d.F32(), 1.5f);
  EXPECT_EQ(d.F64(), -2.25);
  EXPECT_TRUE(std::isinf(d.F64()));
  EXPECT_EQ(d.String(16), "r4");
  EXPECT_NO_THROW(d.ExpectEnd());
}

TEST(Wire, IsLittleEndianWithoutPadding) {
  Encoder e;
  e.U8(1);
  e.U32(0x04030201);
  const Bytes bytes = e.Take();
  ASSERT_EQ(bytes.size(), 5u);
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_EQ(bytes[4], 0x04);
}

TEST(Wire, TruncatedFieldThrows) {
  const Bytes bytes{1, 2, 3};
  Decoder d(bytes);
  EXPECT_THROW(d.U32(), WireError);
}

TEST(Wire, BlobLongerThanItsLimitOrTheFrameThrows) {
  Encoder e;
  e.String("abcdef");
  const Bytes bytes = e.Take();
  Decoder limited(bytes);
  EXPECT_THROW(limited.String(3), WireError);
  Bytes lying = bytes;
  lying[0] = 200;  // claims 200 bytes, frame has 6
  Decoder d(lying);
  EXPECT_THROW(d.String(1000), WireError);
}

TEST(Wire, TrailingBytesAreReported) {
  const Bytes bytes{1, 2};
  Decoder d(bytes);
  d.U8();
  EXPECT_THROW(d.ExpectEnd(), WireError);
}

}  // namespace
}  // namespace overwatch::nodes::wire
