#pragma once
// SecurityOptions -> Fast DDS participant properties: the only place Fast DDS's dds.sec.*
// properties are set.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "overwatch/dds/security.hpp"

namespace overwatch::dds::fastdds {

// Adds the builtin plugins' properties (PKI-DH, Access-Permissions, AES-GCM-GMAC) on the
// enclave's files to qos; nothing when security is disabled.
void ApplySecurity(const SecurityOptions& security,
                   eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace overwatch::dds::fastdds
