#include "cyclone_qos.hpp"

namespace overwatch::dds::cyclone {

namespace {

dds_duration_t ToDuration(const std::optional<Duration>& d) {
  return d ? static_cast<dds_duration_t>(d->count()) : DDS_INFINITY;
}

dds_reliability_kind_t ToKind(Reliability r) {
  switch (r) {
    case Reliability::kBestEffort: return DDS_RELIABILITY_BEST_EFFORT;
    case Reliability::kReliable: return DDS_RELIABILITY_RELIABLE;
  }
  return DDS_RELIABILITY_RELIABLE;
}

dds_durability_kind_t ToKind(Durability d) {
  switch (d) {
    case Durability::kVolatile: return DDS_DURABILITY_VOLATILE;
    case Durability::kTransientLocal: return DDS_DURABILITY_TRANSIENT_LOCAL;
  }
  return DDS_DURABILITY_VOLATILE;
}

dds_history_kind_t ToKind(History h) {
  switch (h) {
    case History::kKeepLast: return DDS_HISTORY_KEEP_LAST;
    case History::kKeepAll: return DDS_HISTORY_KEEP_ALL;
  }
  return DDS_HISTORY_KEEP_LAST;
}

dds_liveliness_kind_t ToKind(LivelinessKind l) {
  switch (l) {
    case LivelinessKind::kAutomatic: return DDS_LIVELINESS_AUTOMATIC;
    case LivelinessKind::kManualByParticipant: return DDS_LIVELINESS_MANUAL_BY_PARTICIPANT;
    case LivelinessKind::kManualByTopic: return DDS_LIVELINESS_MANUAL_BY_TOPIC;
  }
  return DDS_LIVELINESS_AUTOMATIC;
}

// Cyclone sizes its buffers per sample on its own: SampleSize needs nothing here, but the
// switch keeps this function exhaustive when SampleSize grows.
void ApplySampleSize(SampleSize s, dds_qos_t*) {
  switch (s) {
    case SampleSize::kSmall: return;
    case SampleSize::kLarge: return;
  }
}

}  // namespace

QosPtr ToQos(const QosProfile& p, const std::vector<std::uint8_t>& user_data) {
  QosPtr qos(dds_create_qos());
  // Max blocking time of a reliable write when the history is full (Fast DDS's default).
  dds_qset_reliability(qos.get(), ToKind(p.reliability), DDS_MSECS(100));
  dds_qset_durability(qos.get(), ToKind(p.durability));
  dds_qset_history(qos.get(), ToKind(p.history), p.depth);
  dds_qset_deadline(qos.get(), ToDuration(p.deadline));
  dds_qset_lifespan(qos.get(), ToDuration(p.lifespan));
  dds_qset_liveliness(qos.get(), ToKind(p.liveliness), ToDuration(p.liveliness_lease));
  // XCDR1 only: Cyclone 0.10 would otherwise use XCDR2, which Fast DDS 2.9 cannot read.
  const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(qos.get(), 1, xcdr1);
  ApplySampleSize(p.sample_size, qos.get());
  if (!user_data.empty()) dds_qset_userdata(qos.get(), user_data.data(), user_data.size());
  return qos;
}

QosPolicy FromPolicyId(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_RELIABILITY_QOS_POLICY_ID: return QosPolicy::kReliability;
    case DDS_DURABILITY_QOS_POLICY_ID: return QosPolicy::kDurability;
    case DDS_DEADLINE_QOS_POLICY_ID: return QosPolicy::kDeadline;
    case DDS_LIVELINESS_QOS_POLICY_ID: return QosPolicy::kLiveliness;
    case DDS_HISTORY_QOS_POLICY_ID: return QosPolicy::kHistory;
    case DDS_RESOURCELIMITS_QOS_POLICY_ID: return QosPolicy::kResourceLimits;
    case DDS_OWNERSHIP_QOS_POLICY_ID: return QosPolicy::kOwnership;
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return QosPolicy::kDestinationOrder;
    case DDS_PRESENTATION_QOS_POLICY_ID: return QosPolicy::kPresentation;
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return QosPolicy::kLatencyBudget;
    case DDS_PARTITION_QOS_POLICY_ID: return QosPolicy::kPartition;
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return QosPolicy::kDataRepresentation;
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return QosPolicy::kTypeConsistency;
    default: return QosPolicy::kOther;  // policies that take no part in matching
  }
}

}  // namespace overwatch::dds::cyclone
