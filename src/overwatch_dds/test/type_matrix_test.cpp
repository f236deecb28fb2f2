// Every topic type of idl/ (the generated list), on its own topic with its own QoS profile,
// from each vendor to each vendor (Fast DDS -> Fast DDS, Cyclone -> Cyclone, and both
// cross-vendor directions), all in one process: generated samples (every field set) must arrive
// field for field equal.
#include <gtest/gtest.h>

#include <tuple>
#include <type_traits>

#include "overwatch/dds/topics.hpp"
#include "overwatch/msgs/ros2msg.hpp"
#include "overwatch/msgs/topic_types.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

// The deployment's topic and profile of a topic type (topics.md); a type the deployment does
// not publish yet gets a topic of its own and the default profile.
template <class T>
struct Case {
  static std::string Topic() { return "rt/matrix/" + std::string(msgs::Ros2Msg<T>::kName); }
  static QosProfile Qos() {
    QosProfile qos;  // reliable, volatile, keep last 10: the rmw default
    qos.name = "default";
    return qos;
  }
};

#define OVERWATCH_CASE(T, topic, profile)                   \
  template <>                                               \
  struct Case<T> {                                          \
    static std::string Topic() { return topic; }            \
    static QosProfile Qos() { return QosProfile::profile; } \
  };
OVERWATCH_CASE(msgs::Image, topics::CameraImage("r4", topics::CameraSide::kLeft), Images())
OVERWATCH_CASE(msgs::LaserScan, topics::Scan("r4"), SensorData())
OVERWATCH_CASE(msgs::Odometry, topics::Odometry("r4"), SensorData())
OVERWATCH_CASE(msgs::OccupancyGrid, std::string(topics::kMap), Map())
OVERWATCH_CASE(msgs::Clock, std::string(topics::kClock), Clock())
OVERWATCH_CASE(msgs::Twist, topics::CmdVel("r4"), Commands())
OVERWATCH_CASE(msgs::RobotMessage, topics::Message("r4"), Messages())
OVERWATCH_CASE(msgs::SonarRing, topics::Sonar("r4"), SensorData())
OVERWATCH_CASE(msgs::CompassHeading, topics::Compass("r4"), SensorData())
OVERWATCH_CASE(msgs::PanTiltState, topics::PanTiltState("r4", topics::CameraSide::kRight),
               SensorData())
OVERWATCH_CASE(msgs::PanTiltCommand, topics::PanTiltCommand("r4", topics::CameraSide::kRight),
               Commands())
OVERWATCH_CASE(msgs::PositionReport, std::string(topics::kMapPositions), SensorData())
OVERWATCH_CASE(msgs::ObstacleReport, std::string(topics::kMapObstacles), SensorData())
#undef OVERWATCH_CASE

// Every @topic struct of idl/, in IDL order; a type's index there picks its domains.
using TopicTypes = msgs::TopicTypes<::testing::Types>;
using TopicTuple = msgs::TopicTypes<std::tuple>;

template <class T, class Tuple>
struct IndexOf;
template <class T, class... Rest>
struct IndexOf<T, std::tuple<T, Rest...>> : std::integral_constant<int, 0> {};
template <class T, class First, class... Rest>
struct IndexOf<T, std::tuple<First, Rest...>>
    : std::integral_constant<int, 1 + IndexOf<T, std::tuple<Rest...>>::value> {};

static_assert(kMatrixDomainBase + 4 * std::tuple_size_v<TopicTuple> <= 160,
              "the type matrix outgrew its domains 100-159 (test_support.hpp)");

enum Pair : int { kFastToFast, kCycloneToCyclone, kFastToCyclone, kCycloneToFast };

template <class T>
void ExpectDelivered(Vendor from, Vendor to, Pair pair) {
  const int domain = kMatrixDomainBase + 4 * IndexOf<T, TopicTuple>::value + pair;
  Participant publisher(Options(from, domain, "matrix_pub"));
  Participant subscriber(Options(to, domain, "matrix_sub"));
  // Depth 3 so that three samples written back to back all fit the history.
  const QosProfile qos = Case<T>::Qos().WithHistory(History::kKeepLast, 3);
  Reader<T> reader(subscriber, Case<T>::Topic(), qos);
  Writer<T> writer(publisher, Case<T>::Topic(), qos);
  std::mt19937 rng(1234 + domain);
  const std::vector<T> sent{MakeSample<T>(rng), MakeSample<T>(rng), MakeSample<T>(rng)};
  const std::vector<T> received = Exchange(writer, reader, sent, qos.reliability);
  ASSERT_EQ(received.size(), sent.size()) << Case<T>::Topic() << " domain " << domain;
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_TRUE(received[i] == sent[i]) << Case<T>::Topic() << " sample " << i;
  }
}

template <class T>
class TypeMatrix : public ::testing::Test {};

class TypeNames {
 public:
  template <class T>
  static std::string GetName(int) {
    std::string name = Case<T>::Topic().substr(3);  // "rt/r4/sonar" -> "r4_sonar"
    for (auto& c : name) c = (c == '/') ? '_' : c;
    return name;
  }
};

TYPED_TEST_SUITE(TypeMatrix, TopicTypes, TypeNames);

TYPED_TEST(TypeMatrix, FastDdsToFastDds) {
  ExpectDelivered<TypeParam>(Vendor::kFastDds, Vendor::kFastDds, kFastToFast);
}

TYPED_TEST(TypeMatrix, CycloneToCyclone) {
  ExpectDelivered<TypeParam>(Vendor::kCycloneDds, Vendor::kCycloneDds, kCycloneToCyclone);
}

TYPED_TEST(TypeMatrix, FastDdsToCyclone) {
  ExpectDelivered<TypeParam>(Vendor::kFastDds, Vendor::kCycloneDds, kFastToCyclone);
}

TYPED_TEST(TypeMatrix, CycloneToFastDds) {
  ExpectDelivered<TypeParam>(Vendor::kCycloneDds, Vendor::kFastDds, kCycloneToFast);
}

}  // namespace
}  // namespace overwatch::dds::test
