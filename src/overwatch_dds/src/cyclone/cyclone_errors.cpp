#include "cyclone_errors.hpp"

#include <string>

namespace overwatch::dds::cyclone {

dds_return_t Check(dds_return_t rc, detail::Operation operation, std::string_view context) {
  if (rc >= 0) return rc;
  detail::ThrowVendorError(operation,
                           std::string(context) + ": Cyclone DDS " + dds_strretcode(rc));
}

}  // namespace overwatch::dds::cyclone
