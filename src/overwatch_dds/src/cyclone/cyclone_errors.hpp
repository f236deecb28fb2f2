#pragma once
// Cyclone DDS return codes -> overwatch_dds exceptions: the only place for this vendor.
#include <string_view>

#include <dds/dds.h>

#include "../vendor_error.hpp"

namespace overwatch::dds::cyclone {

// Returns rc when it is >= 0 (an entity handle or a count); throws (by operation) otherwise,
// with the message "<context>: Cyclone DDS <code name>".
dds_return_t Check(dds_return_t rc, detail::Operation operation, std::string_view context);

}  // namespace overwatch::dds::cyclone
