#pragma once
// Shared by both vendor backends (no vendor header): the SecurityError for a participant the
// vendor refused to create with security on, from what its log said at that moment.
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/dds/security.hpp"

namespace overwatch::dds::detail {

// One line: "<file>: refused by <vendor> (enclave <e>): <first vendor log line>". The file is
// the one the vendor's words point at (permissions, governance, certificate, key, CA); the
// enclave's directory when they point at none.
SecurityError SecurityRefusal(const SecurityOptions& security, std::string_view vendor,
                              const std::vector<std::string>& vendor_log);

}  // namespace overwatch::dds::detail
