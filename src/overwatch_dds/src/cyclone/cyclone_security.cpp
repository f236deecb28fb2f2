#include "cyclone_security.hpp"

#include <string>
#include <utility>
#include <vector>

#ifndef OVERWATCH_CYCLONE_SECURITY_DIR
#error "OVERWATCH_CYCLONE_SECURITY_DIR must be defined by the build (Cyclone's security plugins)"
#endif

namespace overwatch::dds::cyclone {

namespace {

std::string FileUri(const std::filesystem::path& file) {
  return "file:" + std::filesystem::absolute(file).string();
}

std::string Plugin(const char* name) {
  return std::string(OVERWATCH_CYCLONE_SECURITY_DIR) + "/lib" + name + ".so";
}

}  // namespace

void ApplySecurity(const SecurityOptions& security, dds_qos_t* qos) {
  if (!security.enabled) return;
  const std::vector<std::pair<std::string, std::string>> properties = {
      {"dds.sec.auth.library.path", Plugin("dds_security_auth")},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.auth.identity_ca", FileUri(security.identity_ca)},
      {"dds.sec.auth.identity_certificate", FileUri(security.certificate)},
      {"dds.sec.auth.private_key", FileUri(security.private_key)},
      {"dds.sec.access.library.path", Plugin("dds_security_ac")},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.access.permissions_ca", FileUri(security.permissions_ca)},
      {"dds.sec.access.governance", FileUri(security.governance)},
      {"dds.sec.access.permissions", FileUri(security.permissions)},
      {"dds.sec.crypto.library.path", Plugin("dds_security_crypto")},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
  };
  for (const auto& [name, value] : properties) dds_qset_prop(qos, name.c_str(), value.c_str());
}

}  // namespace overwatch::dds::cyclone
