#pragma once
// QosProfile -> Cyclone DDS QoS: a pure function, exhaustive over the profile's enums. The
// same dds_qos_t serves writers and readers.
#include <memory>

#include <dds/dds.h>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds::cyclone {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr ToQos(const QosProfile& profile);

// The policy named by an incompatible-QoS status.
QosPolicy FromPolicyId(dds_qos_policy_id_t id);

}  // namespace overwatch::dds::cyclone
