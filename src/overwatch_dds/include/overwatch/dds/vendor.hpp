#pragma once
// Which DDS implementation a process uses, chosen at run time (never by #ifdef).
#include <cstdint>
#include <optional>
#include <string_view>

namespace overwatch::dds {

enum class Vendor : std::uint8_t {
  kFastDds,     // eProsima Fast DDS 2.9
  kCycloneDds,  // Eclipse Cyclone DDS 0.10
};

// "fastdds" / "cyclonedds": the spelling of OVERWATCH_DDS.
std::string_view to_string(Vendor vendor);

// Exact, case-sensitive match of to_string; empty for anything else.
std::optional<Vendor> ParseVendor(std::string_view name);

inline constexpr const char* kVendorEnvVar = "OVERWATCH_DDS";

// Reads OVERWATCH_DDS: unset or empty gives kFastDds. Throws UnknownVendorError (naming the
// variable, the value and the allowed values) for anything else.
Vendor VendorFromEnvironment();

}  // namespace overwatch::dds
