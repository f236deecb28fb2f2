#pragma once
// Fast DDS return codes -> overwatch_dds exceptions: the only place for this vendor.
#include <string_view>

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastrtps/types/TypesBase.h>

#include "../vendor_error.hpp"

namespace overwatch::dds::fastdds {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

std::string_view ReturnCodeName(const ReturnCode& rc);

// Throws (by operation) unless rc is RETCODE_OK; the message is "<context>: <code name>".
void Check(const ReturnCode& rc, detail::Operation operation, std::string_view context);

// Fast DDS factories return nullptr on failure: throws EntityError "<context>: creation failed".
template <class Entity>
Entity* CheckCreated(Entity* entity, std::string_view context) {
  if (entity == nullptr) {
    detail::ThrowVendorError(detail::Operation::kCreate,
                             std::string(context) + ": Fast DDS creation failed");
  }
  return entity;
}

}  // namespace overwatch::dds::fastdds
