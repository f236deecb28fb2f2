#pragma once
// Fast DDS listeners that feed an EntityEvents (which outlives the listened entity).
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "overwatch/dds/events.hpp"

namespace overwatch::dds::fastdds {

class WriterListener : public eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit WriterListener(EntityEvents& events) : events_(events) {}

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;

 private:
  EntityEvents& events_;
};

class ReaderListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit ReaderListener(EntityEvents& events) : events_(events) {}

  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;

 private:
  EntityEvents& events_;
};

}  // namespace overwatch::dds::fastdds
