#include "fastdds_errors.hpp"

#include <string>

namespace overwatch::dds::fastdds {

std::string_view ReturnCodeName(const ReturnCode& rc) {
  switch (rc()) {
    case ReturnCode::RETCODE_OK: return "OK";
    case ReturnCode::RETCODE_ERROR: return "ERROR";
    case ReturnCode::RETCODE_UNSUPPORTED: return "UNSUPPORTED";
    case ReturnCode::RETCODE_BAD_PARAMETER: return "BAD_PARAMETER";
    case ReturnCode::RETCODE_PRECONDITION_NOT_MET: return "PRECONDITION_NOT_MET";
    case ReturnCode::RETCODE_OUT_OF_RESOURCES: return "OUT_OF_RESOURCES";
    case ReturnCode::RETCODE_NOT_ENABLED: return "NOT_ENABLED";
    case ReturnCode::RETCODE_IMMUTABLE_POLICY: return "IMMUTABLE_POLICY";
    case ReturnCode::RETCODE_INCONSISTENT_POLICY: return "INCONSISTENT_POLICY";
    case ReturnCode::RETCODE_ALREADY_DELETED: return "ALREADY_DELETED";
    case ReturnCode::RETCODE_TIMEOUT: return "TIMEOUT";
    case ReturnCode::RETCODE_NO_DATA: return "NO_DATA";
    case ReturnCode::RETCODE_ILLEGAL_OPERATION: return "ILLEGAL_OPERATION";
    case ReturnCode::RETCODE_NOT_ALLOWED_BY_SECURITY: return "NOT_ALLOWED_BY_SECURITY";
  }
  return "UNKNOWN";
}

void Check(const ReturnCode& rc, detail::Operation operation, std::string_view context) {
  if (rc == ReturnCode::RETCODE_OK) return;
  detail::ThrowVendorError(operation,
                           std::string(context) + ": Fast DDS " + std::string(ReturnCodeName(rc)));
}

}  // namespace overwatch::dds::fastdds
