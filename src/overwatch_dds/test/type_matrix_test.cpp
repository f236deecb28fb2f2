// Every topic type, on its own topic with its own QoS profile, from each vendor to each vendor
// (Fast DDS -> Fast DDS, Cyclone -> Cyclone, and both cross-vendor directions), all in one
// process: the samples must arrive field for field equal.
#include <gtest/gtest.h>

#include "overwatch/dds/topics.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {
namespace {

// Index (for the domain id), topic and profile of each type.
template <class T>
struct Case;

#define OVERWATCH_CASE(T, index, topic, profile)          \
  template <>                                             \
  struct Case<T> {                                        \
    static constexpr int kIndex = index;                  \
    static std::string Topic() { return topic; }          \
    static QosProfile Qos() { return QosProfile::profile; } \
  };
OVERWATCH_CASE(msgs::Image, 0, topics::CameraImage("r4", topics::CameraSide::kLeft), Images())
OVERWATCH_CASE(msgs::LaserScan, 1, topics::Scan("r4"), SensorData())
OVERWATCH_CASE(msgs::Odometry, 2, topics::Odometry("r4"), SensorData())
OVERWATCH_CASE(msgs::OccupancyGrid, 3, std::string(topics::kMap), Map())
OVERWATCH_CASE(msgs::Clock, 4, std::string(topics::kClock), Clock())
OVERWATCH_CASE(msgs::Twist, 5, topics::CmdVel("r4"), Commands())
OVERWATCH_CASE(msgs::RobotMessage, 6, topics::Message("r4"), Messages())
OVERWATCH_CASE(msgs::SonarRing, 7, topics::Sonar("r4"), SensorData())
OVERWATCH_CASE(msgs::CompassHeading, 8, topics::Compass("r4"), SensorData())
OVERWATCH_CASE(msgs::PanTiltState, 9, topics::PanTiltState("r4", topics::CameraSide::kRight),
               SensorData())
OVERWATCH_CASE(msgs::PanTiltCommand, 10,
               topics::PanTiltCommand("r4", topics::CameraSide::kRight), Commands())
OVERWATCH_CASE(msgs::PositionReport, 11, std::string(topics::kMapPositions), SensorData())
OVERWATCH_CASE(msgs::ObstacleReport, 12, std::string(topics::kMapObstacles), SensorData())
#undef OVERWATCH_CASE

enum Pair : int { kFastToFast, kCycloneToCyclone, kFastToCyclone, kCycloneToFast };

template <class T>
void ExpectDelivered(Vendor from, Vendor to, Pair pair) {
  const int domain = kMatrixDomainBase + 4 * Case<T>::kIndex + pair;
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

using TopicTypes =
    ::testing::Types<msgs::Image, msgs::LaserScan, msgs::Odometry, msgs::OccupancyGrid,
                     msgs::Clock, msgs::Twist, msgs::RobotMessage, msgs::SonarRing,
                     msgs::CompassHeading, msgs::PanTiltState, msgs::PanTiltCommand,
                     msgs::PositionReport, msgs::ObstacleReport>;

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
