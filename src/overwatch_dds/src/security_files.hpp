#pragma once
// What SecurityOptions::Validate checks inside the files, with OpenSSL, before a vendor sees
// them: both vendors refuse bad files, but Fast DDS 2.9 does not say which file or why. Each
// check throws SecurityError "<file>: <what is wrong>".
#include "overwatch/dds/security.hpp"

namespace overwatch::dds::detail {

// The certificate chains to the identity CA and is valid now; the key is the certificate's;
// governance and permissions are S/MIME signed by the permissions CA; the permissions'
// validity window contains now.
void CheckSecurityFileContents(const SecurityOptions& security);

}  // namespace overwatch::dds::detail
