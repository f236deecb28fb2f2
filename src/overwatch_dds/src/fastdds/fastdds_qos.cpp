#include "fastdds_qos.hpp"

namespace overwatch::dds::fastdds {

namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

Duration_t ToDuration(const std::optional<Duration>& d) {
  if (!d) return eprosima::fastrtps::c_TimeInfinite;
  const auto ns = d->count();
  return Duration_t(static_cast<std::int32_t>(ns / 1'000'000'000),
                    static_cast<std::uint32_t>(ns % 1'000'000'000));
}

fdds::ReliabilityQosPolicyKind ToKind(Reliability r) {
  switch (r) {
    case Reliability::kBestEffort: return fdds::BEST_EFFORT_RELIABILITY_QOS;
    case Reliability::kReliable: return fdds::RELIABLE_RELIABILITY_QOS;
  }
  return fdds::RELIABLE_RELIABILITY_QOS;
}

fdds::DurabilityQosPolicyKind ToKind(Durability d) {
  switch (d) {
    case Durability::kVolatile: return fdds::VOLATILE_DURABILITY_QOS;
    case Durability::kTransientLocal: return fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  }
  return fdds::VOLATILE_DURABILITY_QOS;
}

fdds::HistoryQosPolicyKind ToKind(History h) {
  switch (h) {
    case History::kKeepLast: return fdds::KEEP_LAST_HISTORY_QOS;
    case History::kKeepAll: return fdds::KEEP_ALL_HISTORY_QOS;
  }
  return fdds::KEEP_LAST_HISTORY_QOS;
}

fdds::LivelinessQosPolicyKind ToKind(LivelinessKind l) {
  switch (l) {
    case LivelinessKind::kAutomatic: return fdds::AUTOMATIC_LIVELINESS_QOS;
    case LivelinessKind::kManualByParticipant: return fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS;
    case LivelinessKind::kManualByTopic: return fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  }
  return fdds::AUTOMATIC_LIVELINESS_QOS;
}

fdds::PublishModeQosPolicyKind ToPublishMode(SampleSize s) {
  switch (s) {
    case SampleSize::kSmall: return fdds::SYNCHRONOUS_PUBLISH_MODE;
    case SampleSize::kLarge: return fdds::ASYNCHRONOUS_PUBLISH_MODE;
  }
  return fdds::SYNCHRONOUS_PUBLISH_MODE;
}

// The policies both entity kinds share. Data sharing is off (user data goes through the
// configured transports); XCDR1 is the only representation (Cyclone interop, @final types).
template <class Qos>
void ApplyCommon(const QosProfile& p, bool bounded_type, const std::vector<std::uint8_t>& user_data,
                 Qos& qos) {
  if (!user_data.empty()) qos.user_data().data_vec(user_data);
  qos.reliability().kind = ToKind(p.reliability);
  qos.durability().kind = ToKind(p.durability);
  qos.history().kind = ToKind(p.history);
  qos.history().depth = p.depth;
  qos.deadline().period = ToDuration(p.deadline);
  qos.lifespan().duration = ToDuration(p.lifespan);
  qos.liveliness().kind = ToKind(p.liveliness);
  qos.liveliness().lease_duration = ToDuration(p.liveliness_lease);
  if (p.liveliness_lease) {
    qos.liveliness().announcement_period = ToDuration(*p.liveliness_lease / 3);
  }
  qos.endpoint().history_memory_policy =
      bounded_type ? eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE
                   : eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();
}

}  // namespace

fdds::DataWriterQos ToWriterQos(const QosProfile& profile, bool bounded_type,
                                const std::vector<std::uint8_t>& user_data) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  ApplyCommon(profile, bounded_type, user_data, qos);
  qos.publish_mode().kind = ToPublishMode(profile.sample_size);
  qos.representation().m_value = {fdds::XCDR_DATA_REPRESENTATION};
  return qos;
}

fdds::DataReaderQos ToReaderQos(const QosProfile& profile, bool bounded_type,
                                const std::vector<std::uint8_t>& user_data) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  ApplyCommon(profile, bounded_type, user_data, qos);
  qos.type_consistency().representation.m_value = {fdds::XCDR_DATA_REPRESENTATION};
  return qos;
}

QosPolicy FromPolicyId(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::RELIABILITY_QOS_POLICY_ID: return QosPolicy::kReliability;
    case fdds::DURABILITY_QOS_POLICY_ID: return QosPolicy::kDurability;
    case fdds::DEADLINE_QOS_POLICY_ID: return QosPolicy::kDeadline;
    case fdds::LIVELINESS_QOS_POLICY_ID: return QosPolicy::kLiveliness;
    case fdds::HISTORY_QOS_POLICY_ID: return QosPolicy::kHistory;
    case fdds::RESOURCELIMITS_QOS_POLICY_ID: return QosPolicy::kResourceLimits;
    case fdds::OWNERSHIP_QOS_POLICY_ID: return QosPolicy::kOwnership;
    case fdds::DESTINATIONORDER_QOS_POLICY_ID: return QosPolicy::kDestinationOrder;
    case fdds::PRESENTATION_QOS_POLICY_ID: return QosPolicy::kPresentation;
    case fdds::LATENCYBUDGET_QOS_POLICY_ID: return QosPolicy::kLatencyBudget;
    case fdds::PARTITION_QOS_POLICY_ID: return QosPolicy::kPartition;
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID: return QosPolicy::kDataRepresentation;
    case fdds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID: return QosPolicy::kTypeConsistency;
    default: return QosPolicy::kOther;  // Fast DDS has ~35 ids; the rest are not matched on
  }
}

}  // namespace overwatch::dds::fastdds
