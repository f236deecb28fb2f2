#pragma once
// SecurityOptions -> Cyclone DDS participant QoS properties: the only place Cyclone's dds.sec.*
// properties are set. The plugins are the Debian build's (OVERWATCH_CYCLONE_SECURITY_DIR).
#include <dds/dds.h>

#include "overwatch/dds/security.hpp"

namespace overwatch::dds::cyclone {

// Sets the builtin plugins (libdds_security_auth, _ac, _crypto) and the enclave's files on
// qos; nothing when security is disabled.
void ApplySecurity(const SecurityOptions& security, dds_qos_t* qos);

}  // namespace overwatch::dds::cyclone
