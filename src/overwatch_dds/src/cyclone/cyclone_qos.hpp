#pragma once
// QosProfile -> Cyclone DDS QoS: a pure function, exhaustive over the profile's enums. The
// same dds_qos_t serves writers and readers.
#include <cstdint>
#include <memory>
#include <vector>

#include <dds/dds.h>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds::cyclone {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

// user_data: the endpoint's USER_DATA (type_hash.hpp: "typehash=RIHS01_...;"), none if empty.
QosPtr ToQos(const QosProfile& profile, const std::vector<std::uint8_t>& user_data = {});

// The policy named by an incompatible-QoS status.
QosPolicy FromPolicyId(dds_qos_policy_id_t id);

}  // namespace overwatch::dds::cyclone
