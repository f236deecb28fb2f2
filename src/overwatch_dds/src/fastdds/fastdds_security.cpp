#include "fastdds_security.hpp"

#include <string>
#include <utility>
#include <vector>

namespace overwatch::dds::fastdds {

namespace {

std::string FileUri(const std::filesystem::path& file) {
  return "file://" + std::filesystem::absolute(file).string();
}

}  // namespace

void ApplySecurity(const SecurityOptions& security,
                   eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (!security.enabled) return;
  const std::vector<std::pair<std::string, std::string>> properties = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", FileUri(security.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", FileUri(security.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", FileUri(security.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca",
       FileUri(security.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", FileUri(security.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", FileUri(security.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : properties) {
    qos.properties().properties().emplace_back(name, value);
  }
}

}  // namespace overwatch::dds::fastdds
