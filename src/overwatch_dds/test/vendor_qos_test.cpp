// The per-vendor QoS translations (pure functions) give the vendor settings each profile names.
#include <gtest/gtest.h>

#include "../src/cyclone/cyclone_qos.hpp"
#include "../src/fastdds/fastdds_qos.hpp"

namespace overwatch::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

TEST(FastDdsQos, ProfilesTranslateToWriterAndReaderQos) {
  const auto map_writer = fastdds::ToWriterQos(QosProfile::Map(), false);
  EXPECT_EQ(map_writer.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(map_writer.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(map_writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(map_writer.history().depth, 1);
  ASSERT_EQ(map_writer.representation().m_value.size(), 1u);
  EXPECT_EQ(map_writer.representation().m_value[0], fdds::XCDR_DATA_REPRESENTATION);

  const auto sensors = fastdds::ToReaderQos(QosProfile::SensorData(), false);
  EXPECT_EQ(sensors.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(sensors.history().depth, 5);
  EXPECT_EQ(sensors.deadline().period, eprosima::fastrtps::c_TimeInfinite);

  const auto commands = fastdds::ToReaderQos(QosProfile::Commands(std::chrono::milliseconds(250)), true);
  EXPECT_EQ(commands.deadline().period, eprosima::fastrtps::Duration_t(0, 250'000'000));
  EXPECT_EQ(commands.liveliness().lease_duration, eprosima::fastrtps::Duration_t(1, 0));
  EXPECT_EQ(commands.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);
  EXPECT_EQ(commands.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE);
  EXPECT_EQ(sensors.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);

  EXPECT_EQ(fastdds::ToWriterQos(QosProfile::Images(), false).publish_mode().kind,
            fdds::ASYNCHRONOUS_PUBLISH_MODE);
  EXPECT_EQ(fastdds::ToWriterQos(QosProfile::Messages(), true).publish_mode().kind,
            fdds::SYNCHRONOUS_PUBLISH_MODE);
  EXPECT_EQ(fastdds::ToWriterQos(QosProfile::Messages(), true).data_sharing().kind(), fdds::OFF);
}

TEST(FastDdsQos, PolicyIdsMapToNames) {
  EXPECT_EQ(fastdds::FromPolicyId(fdds::RELIABILITY_QOS_POLICY_ID), QosPolicy::kReliability);
  EXPECT_EQ(fastdds::FromPolicyId(fdds::DURABILITY_QOS_POLICY_ID), QosPolicy::kDurability);
  EXPECT_EQ(fastdds::FromPolicyId(fdds::DEADLINE_QOS_POLICY_ID), QosPolicy::kDeadline);
  EXPECT_EQ(fastdds::FromPolicyId(fdds::USERDATA_QOS_POLICY_ID), QosPolicy::kOther);
}

TEST(CycloneQos, ProfilesTranslate) {
  const auto map = cyclone::ToQos(QosProfile::Map());
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking = 0;
  ASSERT_TRUE(dds_qget_reliability(map.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
  dds_durability_kind_t durability{};
  ASSERT_TRUE(dds_qget_durability(map.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_history_kind_t history{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(map.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 1);

  const auto commands = cyclone::ToQos(QosProfile::Commands(std::chrono::milliseconds(250)));
  dds_duration_t deadline = 0;
  ASSERT_TRUE(dds_qget_deadline(commands.get(), &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(250));
  dds_liveliness_kind_t liveliness{};
  dds_duration_t lease = 0;
  ASSERT_TRUE(dds_qget_liveliness(commands.get(), &liveliness, &lease));
  EXPECT_EQ(liveliness, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(lease, DDS_SECS(1));

  uint32_t n = 0;
  dds_data_representation_id_t* ids = nullptr;
  ASSERT_TRUE(dds_qget_data_representation(commands.get(), &n, &ids));
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(ids[0], DDS_DATA_REPRESENTATION_XCDR1);
  dds_free(ids);

  const auto sensors = cyclone::ToQos(QosProfile::SensorData());
  ASSERT_TRUE(dds_qget_reliability(sensors.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_BEST_EFFORT);
  ASSERT_TRUE(dds_qget_deadline(sensors.get(), &deadline));
  EXPECT_EQ(deadline, DDS_INFINITY);
}

TEST(CycloneQos, PolicyIdsMapToNames) {
  EXPECT_EQ(cyclone::FromPolicyId(DDS_RELIABILITY_QOS_POLICY_ID), QosPolicy::kReliability);
  EXPECT_EQ(cyclone::FromPolicyId(DDS_DATA_REPRESENTATION_QOS_POLICY_ID),
            QosPolicy::kDataRepresentation);
  EXPECT_EQ(cyclone::FromPolicyId(DDS_USERDATA_QOS_POLICY_ID), QosPolicy::kOther);
}

}  // namespace
}  // namespace overwatch::dds

namespace overwatch::dds {
namespace {

// Lifespan and the liveliness kind (QoS-file keys) reach both vendors.
const QosProfile kLifespanManual = QosProfile::Messages()
                                       .WithLifespan(std::chrono::milliseconds(750))
                                       .WithLivelinessLease(std::chrono::seconds(3));

TEST(FastDdsQos, LifespanAndLivelinessKindTranslate) {
  QosProfile p = kLifespanManual;
  p.liveliness = LivelinessKind::kManualByTopic;
  const auto w = fastdds::ToWriterQos(p, true);
  EXPECT_EQ(w.lifespan().duration, eprosima::fastrtps::Duration_t(0, 750'000'000));
  EXPECT_EQ(w.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(w.liveliness().lease_duration, eprosima::fastrtps::Duration_t(3, 0));
  p.liveliness = LivelinessKind::kManualByParticipant;
  EXPECT_EQ(fastdds::ToReaderQos(p, true).liveliness().kind,
            fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS);
  EXPECT_EQ(fastdds::ToReaderQos(QosProfile::Messages(), true).lifespan().duration,
            eprosima::fastrtps::c_TimeInfinite);
}

TEST(CycloneQos, LifespanAndLivelinessKindTranslate) {
  QosProfile p = kLifespanManual;
  p.liveliness = LivelinessKind::kManualByParticipant;
  const auto qos = cyclone::ToQos(p);
  dds_duration_t lifespan = 0;
  ASSERT_TRUE(dds_qget_lifespan(qos.get(), &lifespan));
  EXPECT_EQ(lifespan, DDS_MSECS(750));
  dds_liveliness_kind_t kind{};
  dds_duration_t lease = 0;
  ASSERT_TRUE(dds_qget_liveliness(qos.get(), &kind, &lease));
  EXPECT_EQ(kind, DDS_LIVELINESS_MANUAL_BY_PARTICIPANT);
  EXPECT_EQ(lease, DDS_SECS(3));
  ASSERT_TRUE(dds_qget_lifespan(cyclone::ToQos(QosProfile::Clock()).get(), &lifespan));
  EXPECT_EQ(lifespan, DDS_INFINITY);
}

}  // namespace
}  // namespace overwatch::dds
