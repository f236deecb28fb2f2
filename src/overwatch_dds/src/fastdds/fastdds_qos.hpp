#pragma once
// QosProfile -> Fast DDS entity QoS: pure functions, exhaustive over the profile's enums.
#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds::fastdds {

eprosima::fastdds::dds::DataWriterQos ToWriterQos(const QosProfile& profile);
eprosima::fastdds::dds::DataReaderQos ToReaderQos(const QosProfile& profile);

// The policy named by an incompatible-QoS status.
QosPolicy FromPolicyId(eprosima::fastdds::dds::QosPolicyId_t id);

}  // namespace overwatch::dds::fastdds
