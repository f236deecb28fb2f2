#include "overwatch/dds/vendor.hpp"

#include <cstdlib>
#include <string>

#include "overwatch/dds/errors.hpp"

namespace overwatch::dds {

std::string_view to_string(Vendor vendor) {
  switch (vendor) {
    case Vendor::kFastDds: return "fastdds";
    case Vendor::kCycloneDds: return "cyclonedds";
  }
  return "unknown";
}

std::optional<Vendor> ParseVendor(std::string_view name) {
  for (Vendor v : {Vendor::kFastDds, Vendor::kCycloneDds}) {
    if (name == to_string(v)) return v;
  }
  return std::nullopt;
}

Vendor VendorFromEnvironment() {
  const char* value = std::getenv(kVendorEnvVar);
  if (value == nullptr || *value == '\0') return Vendor::kFastDds;
  if (auto vendor = ParseVendor(value)) return *vendor;
  throw UnknownVendorError(std::string(kVendorEnvVar) + ": unknown vendor \"" + value +
                           "\" (allowed: fastdds, cyclonedds)");
}

}  // namespace overwatch::dds
