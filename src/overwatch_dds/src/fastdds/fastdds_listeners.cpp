#include "fastdds_listeners.hpp"

#include "fastdds_qos.hpp"

namespace overwatch::dds::fastdds {

namespace fdds = eprosima::fastdds::dds;

void WriterListener::on_publication_matched(fdds::DataWriter*,
                                            const fdds::PublicationMatchedStatus& s) {
  events_.OnMatched(s.current_count, s.total_count);
}

void WriterListener::on_offered_deadline_missed(fdds::DataWriter*,
                                                const fdds::OfferedDeadlineMissedStatus& s) {
  events_.OnDeadlineMissed(s.total_count);
}

void WriterListener::on_offered_incompatible_qos(fdds::DataWriter*,
                                                 const fdds::OfferedIncompatibleQosStatus& s) {
  events_.OnIncompatibleQos(FromPolicyId(s.last_policy_id), s.total_count);
}

void WriterListener::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& s) {
  events_.OnLivelinessLost(s.total_count);
}

void ReaderListener::on_data_available(fdds::DataReader*) { events_.OnDataAvailable(); }

void ReaderListener::on_subscription_matched(fdds::DataReader*,
                                             const fdds::SubscriptionMatchedStatus& s) {
  events_.OnMatched(s.current_count, s.total_count);
}

void ReaderListener::on_requested_deadline_missed(
    fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus& s) {
  events_.OnDeadlineMissed(s.total_count);
}

void ReaderListener::on_requested_incompatible_qos(
    fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) {
  events_.OnIncompatibleQos(FromPolicyId(s.last_policy_id), s.total_count);
}

void ReaderListener::on_liveliness_changed(fdds::DataReader*,
                                           const fdds::LivelinessChangedStatus& s) {
  events_.OnLivelinessChanged(s.alive_count, s.not_alive_count);
}

}  // namespace overwatch::dds::fastdds
