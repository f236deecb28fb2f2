#include "vendor_error.hpp"

#include "overwatch/dds/errors.hpp"

namespace overwatch::dds::detail {

void ThrowVendorError(Operation operation, const std::string& message) {
  switch (operation) {
    case Operation::kConfig: throw ConfigError(message);
    case Operation::kCreate: throw EntityError(message);
    case Operation::kIo: throw IoError(message);
  }
  throw DdsError(message);
}

}  // namespace overwatch::dds::detail
