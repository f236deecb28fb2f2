// The generated vendor-neutral structs of both IDLs (idl/ and test/idl): each one's member
// count is what the compiler sees, the sample makers set every member, equality compares every
// member; the constants, bounds and ROS 2 definitions are the IDL's. With every sample member
// set and every member compared, a round trip that equals its input (round_trip_*_test.cpp,
// type_matrix_test.cpp, test_idl_exchange_test.cpp) has converted every member.
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

#include "generated_types.hpp"
#include "overwatch/msgs/ros2msg.hpp"
#include "overwatch/test_msgs/ros2msg.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

// T's members as the compiler counts them: the largest N for which T{a_1, ..., a_N} compiles
// with a_i convertible to anything (mirror structs hold no C arrays, so no brace elision).
struct AnyMember {
  template <class U>
  operator U() const;  // declared only: used in unevaluated contexts
};
template <std::size_t>
using Any = AnyMember;

template <class T, class... A>
auto BraceInit(int) -> decltype(void(T{std::declval<A>()...}), std::true_type{});
template <class T, class... A>
std::false_type BraceInit(...);

template <class T, std::size_t... I>
constexpr bool BraceInitWith(std::index_sequence<I...>) {
  return decltype(BraceInit<T, Any<I>...>(0))::value;
}

template <class T, std::size_t N = 0>
constexpr std::size_t AggregateArity() {
  if constexpr (BraceInitWith<T>(std::make_index_sequence<N + 1>{})) {
    return AggregateArity<T, N + 1>();
  } else {
    return N;
  }
}

template <class T>
class GeneratedStruct : public ::testing::Test {};
TYPED_TEST_SUITE(GeneratedStruct, AllStructs, GeneratedTypeNames);

TYPED_TEST(GeneratedStruct, MemberCountIsWhatTheCompilerSees) {
  using T = TypeParam;
  EXPECT_EQ(AggregateArity<T>(), T::kMemberCount);
  EXPECT_EQ(std::tuple_size_v<std::decay_t<decltype(idl::Members<T>::kPointers)>>,
            T::kMemberCount);
}

TYPED_TEST(GeneratedStruct, SampleSetsEveryMemberToANonDefaultValue) {
  std::mt19937 rng(11);
  const TypeParam sample = MakeSample<TypeParam>(rng);
  ForEachMember<TypeParam>([&sample](auto pointer, const char* name) {
    using Value = std::remove_reference_t<decltype(sample.*pointer)>;
    EXPECT_FALSE(sample.*pointer == std::remove_const_t<Value>{}) << name;
  });
}

TYPED_TEST(GeneratedStruct, EqualityComparesEveryMember) {
  std::mt19937 rng(12);
  const TypeParam sample = MakeSample<TypeParam>(rng);
  EXPECT_TRUE(sample == sample);
  ForEachMember<TypeParam>([&sample](auto pointer, const char* name) {
    TypeParam changed = sample;
    changed.*pointer = {};
    EXPECT_FALSE(changed == sample) << name;
    EXPECT_TRUE(changed != sample) << name;
  });
}

TYPED_TEST(GeneratedStruct, SamplesAreSeeded) {
  std::mt19937 a(5);
  std::mt19937 b(5);
  EXPECT_TRUE(MakeSample<TypeParam>(a) == MakeSample<TypeParam>(b));
  EXPECT_FALSE(MakeSample<TypeParam>(a) == MakeSample<TypeParam>(a));
}

TEST(GeneratedConstants, AreTheIdlValues) {
  EXPECT_EQ(msgs::ReportSource_Constants::ODOMETRY, 167);
  EXPECT_EQ(msgs::ReportSource_Constants::COMPASS, 467);
  EXPECT_EQ(msgs::ObstacleReport_Constants::SENSOR_LADAR, 2);
  EXPECT_EQ(msgs::SONAR_COUNT, std::tuple_size_v<decltype(msgs::SonarRing::ranges)>);
  namespace c = test_msgs::Everything_Constants;
  EXPECT_EQ(c::MODE_A, 1);
  EXPECT_EQ(c::OFFSET, -5);
  EXPECT_EQ(c::BIG, std::uint64_t{1} << 32);
  EXPECT_EQ(c::SCALE, 0.5);
  EXPECT_EQ(c::RATIO, 0.25f);
  EXPECT_EQ(c::NAME, "everything");
  EXPECT_TRUE(c::ENABLED);
  EXPECT_EQ(test_msgs::DOUBLES_SIZE, std::tuple_size_v<decltype(test_msgs::Everything::doubles)>);
  static_assert(std::is_same_v<decltype(msgs::PositionReport::source), std::uint16_t>);
}

TEST(GeneratedBounds, AreTheIdlBounds) {
  EXPECT_EQ(msgs::RobotMessage::kSenderMaxLength, 32u);
  EXPECT_EQ(msgs::RobotMessage::kTextMaxLength, 80u);
  EXPECT_EQ(msgs::ObstacleReport::kRobotMaxLength, 32u);
  EXPECT_EQ(test_msgs::Everything::kBoundedTextMaxLength, 16u);
  EXPECT_EQ(test_msgs::Everything::kBoundedShortsMaxSize, 5u);
  EXPECT_EQ(test_msgs::Everything::kBoundedInnersMaxSize, 3u);
  std::mt19937 rng(3);
  const auto sample = MakeSample<test_msgs::Everything>(rng);
  EXPECT_EQ(sample.bounded_text.size(), 16u);  // bounded strings: exactly their bound
  EXPECT_LE(sample.bounded_shorts.size(), 5u);
  EXPECT_LE(sample.bounded_inners.size(), 3u);
}

TEST(Ros2Msg, DefinitionsFollowTheMsgFormat) {
  EXPECT_EQ(msgs::Ros2Msg<msgs::Header>::kName, "std_msgs/msg/Header");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Header>::kDefinition,
            "builtin_interfaces/Time stamp\n"
            "string frame_id\n"
            "================================================================================\n"
            "MSG: builtin_interfaces/msg/Time\n"
            "int32 sec\n"
            "uint32 nanosec\n");
  const std::string report(msgs::Ros2Msg<msgs::ObstacleReport>::kDefinition);
  EXPECT_EQ(report.find("uint8 SENSOR_SONAR=1\nuint8 SENSOR_LADAR=2\nstd_msgs/Header header\n"),
            0u);
  EXPECT_NE(report.find("\nstring<=32 robot\n"), std::string::npos);
  EXPECT_NE(report.find("\nfloat32[17] sonar_ranges\n"), std::string::npos);
  EXPECT_NE(report.find("\nMSG: sensor_msgs/msg/LaserScan\n"), std::string::npos);
}

TEST(Ros2Msg, EachDependencyAppearsOnceAfterTheType) {
  const std::string odometry(msgs::Ros2Msg<msgs::Odometry>::kDefinition);
  for (const char* dependency :
       {"std_msgs/msg/Header", "builtin_interfaces/msg/Time", "geometry_msgs/msg/PoseWithCovariance",
        "geometry_msgs/msg/Pose", "geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion",
        "geometry_msgs/msg/TwistWithCovariance", "geometry_msgs/msg/Twist",
        "geometry_msgs/msg/Vector3"}) {
    const std::string line = "\nMSG: " + std::string(dependency) + "\n";
    const std::size_t at = odometry.find(line);
    ASSERT_NE(at, std::string::npos) << dependency;
    EXPECT_EQ(odometry.find(line, at + 1), std::string::npos) << dependency;
  }
  const std::string everything(test_msgs::Ros2Msg<test_msgs::Everything>::kDefinition);
  EXPECT_NE(everything.find("\nint16[<=5] bounded_shorts\n"), std::string::npos);
  EXPECT_NE(everything.find("\noverwatch_test_msgs/Inner[] inners\n"), std::string::npos);
  EXPECT_NE(everything.find("\nbyte[16] gid\n"), std::string::npos);
}

}  // namespace
}  // namespace overwatch::dds::test
