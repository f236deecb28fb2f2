#pragma once
// The types that can be a topic's type: each vendor backend instantiates its entities for
// exactly these (OVERWATCH_DDS_FOR_EACH_TOPIC_TYPE), and Writer<T>/Reader<T> refuse others at
// compile time.
#include <type_traits>

#include "overwatch/msgs/all.hpp"

// X(type) for every topic type.
#define OVERWATCH_DDS_FOR_EACH_TOPIC_TYPE(X) \
  X(::overwatch::msgs::Image)                \
  X(::overwatch::msgs::LaserScan)            \
  X(::overwatch::msgs::Odometry)             \
  X(::overwatch::msgs::OccupancyGrid)        \
  X(::overwatch::msgs::Clock)                \
  X(::overwatch::msgs::Twist)                \
  X(::overwatch::msgs::RobotMessage)         \
  X(::overwatch::msgs::SonarRing)            \
  X(::overwatch::msgs::CompassHeading)       \
  X(::overwatch::msgs::PanTiltState)         \
  X(::overwatch::msgs::PanTiltCommand)       \
  X(::overwatch::msgs::PositionReport)       \
  X(::overwatch::msgs::ObstacleReport)

namespace overwatch::dds::detail {

template <class T>
struct IsTopicType : std::false_type {};

#define OVERWATCH_DDS_DECLARE_TOPIC_TYPE(T) \
  template <>                               \
  struct IsTopicType<T> : std::true_type {};
OVERWATCH_DDS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_DECLARE_TOPIC_TYPE)
#undef OVERWATCH_DDS_DECLARE_TOPIC_TYPE

}  // namespace overwatch::dds::detail
