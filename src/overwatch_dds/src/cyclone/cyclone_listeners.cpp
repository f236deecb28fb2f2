#include "cyclone_listeners.hpp"

#include "cyclone_qos.hpp"

namespace overwatch::dds::cyclone {

namespace {

EntityEvents& Events(void* arg) { return *static_cast<EntityEvents*>(arg); }

void OnPublicationMatched(dds_entity_t, const dds_publication_matched_status_t s, void* arg) {
  Events(arg).OnMatched(static_cast<std::int32_t>(s.current_count),
                        static_cast<std::int32_t>(s.total_count));
}

void OnSubscriptionMatched(dds_entity_t, const dds_subscription_matched_status_t s, void* arg) {
  Events(arg).OnMatched(static_cast<std::int32_t>(s.current_count),
                        static_cast<std::int32_t>(s.total_count));
}

void OnOfferedIncompatibleQos(dds_entity_t, const dds_offered_incompatible_qos_status_t s,
                              void* arg) {
  Events(arg).OnIncompatibleQos(FromPolicyId(static_cast<dds_qos_policy_id_t>(s.last_policy_id)),
                                static_cast<std::int32_t>(s.total_count));
}

void OnRequestedIncompatibleQos(dds_entity_t, const dds_requested_incompatible_qos_status_t s,
                                void* arg) {
  Events(arg).OnIncompatibleQos(FromPolicyId(static_cast<dds_qos_policy_id_t>(s.last_policy_id)),
                                static_cast<std::int32_t>(s.total_count));
}

void OnOfferedDeadlineMissed(dds_entity_t, const dds_offered_deadline_missed_status_t s,
                             void* arg) {
  Events(arg).OnDeadlineMissed(static_cast<std::int32_t>(s.total_count));
}

void OnRequestedDeadlineMissed(dds_entity_t, const dds_requested_deadline_missed_status_t s,
                               void* arg) {
  Events(arg).OnDeadlineMissed(static_cast<std::int32_t>(s.total_count));
}

void OnLivelinessLost(dds_entity_t, const dds_liveliness_lost_status_t s, void* arg) {
  Events(arg).OnLivelinessLost(static_cast<std::int32_t>(s.total_count));
}

void OnLivelinessChanged(dds_entity_t, const dds_liveliness_changed_status_t s, void* arg) {
  Events(arg).OnLivelinessChanged(static_cast<std::int32_t>(s.alive_count),
                                  static_cast<std::int32_t>(s.not_alive_count));
}

void OnDataAvailable(dds_entity_t, void* arg) { Events(arg).OnDataAvailable(); }

}  // namespace

ListenerPtr MakeWriterListener(EntityEvents& events) {
  ListenerPtr listener(dds_create_listener(&events));
  dds_lset_publication_matched(listener.get(), &OnPublicationMatched);
  dds_lset_offered_incompatible_qos(listener.get(), &OnOfferedIncompatibleQos);
  dds_lset_offered_deadline_missed(listener.get(), &OnOfferedDeadlineMissed);
  dds_lset_liveliness_lost(listener.get(), &OnLivelinessLost);
  return listener;
}

ListenerPtr MakeReaderListener(EntityEvents& events) {
  ListenerPtr listener(dds_create_listener(&events));
  dds_lset_data_available(listener.get(), &OnDataAvailable);
  dds_lset_subscription_matched(listener.get(), &OnSubscriptionMatched);
  dds_lset_requested_incompatible_qos(listener.get(), &OnRequestedIncompatibleQos);
  dds_lset_requested_deadline_missed(listener.get(), &OnRequestedDeadlineMissed);
  dds_lset_liveliness_changed(listener.get(), &OnLivelinessChanged);
  return listener;
}

}  // namespace overwatch::dds::cyclone
