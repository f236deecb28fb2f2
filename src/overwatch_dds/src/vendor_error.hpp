#pragma once
// Private to overwatch_dds: the exception a failed vendor call becomes, by what was attempted.
// Each backend has one Check() that calls this for every non-OK vendor return code.
#include <cstdint>
#include <string>

namespace overwatch::dds::detail {

enum class Operation : std::uint8_t {
  kConfig,  // loading a vendor configuration -> ConfigError
  kCreate,  // creating an entity -> EntityError
  kIo,      // write / take / return loan -> IoError
};

// Throws ConfigError, EntityError or IoError with message.
[[noreturn]] void ThrowVendorError(Operation operation, const std::string& message);

}  // namespace overwatch::dds::detail
