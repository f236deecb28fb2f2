#pragma once
// QosProfile -> Fast DDS entity QoS: pure functions, exhaustive over the profile's enums.
#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <cstdint>
#include <vector>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds::fastdds {

// bounded_type: the topic type has a fixed maximum serialized size (TopicDataType::is_bounded),
// so histories preallocate exactly; otherwise they grow per sample (PREALLOCATED_WITH_REALLOC,
// as ROS 2 does). Preallocating saves ~25 us per round trip here (docs/dds.md).
// user_data: the endpoint's USER_DATA (type_hash.hpp: "typehash=RIHS01_...;"), none if empty.
eprosima::fastdds::dds::DataWriterQos ToWriterQos(const QosProfile& profile, bool bounded_type,
                                                  const std::vector<std::uint8_t>& user_data = {});
eprosima::fastdds::dds::DataReaderQos ToReaderQos(const QosProfile& profile, bool bounded_type,
                                                  const std::vector<std::uint8_t>& user_data = {});

// The policy named by an incompatible-QoS status.
QosPolicy FromPolicyId(eprosima::fastdds::dds::QosPolicyId_t id);

}  // namespace overwatch::dds::fastdds
