#pragma once
// DDS-Security for a participant, vendor-neutral: the OMG builtin plugins (PKI-DH
// authentication, Access-Permissions, AES-GCM-GMAC) on the files of one enclave of a keystore
// made by deploy/keystore.sh (SROS2's layout, docs/security.md). Each vendor backend turns
// these options into its properties in one function (fastdds_security.cpp,
// cyclone_security.cpp); nothing else in overwatch sets a dds.sec.* property.
#include <filesystem>
#include <string>
#include <string_view>

#include "overwatch/dds/errors.hpp"

namespace overwatch::dds {

// ROS 2's variables, with ROS 2's meaning (differences in docs/security.md).
inline constexpr const char* kSecurityEnableEnvVar = "ROS_SECURITY_ENABLE";      // true|false
inline constexpr const char* kSecurityStrategyEnvVar = "ROS_SECURITY_STRATEGY";  // Enforce|...
inline constexpr const char* kSecurityKeystoreEnvVar = "ROS_SECURITY_KEYSTORE";  // directory
inline constexpr const char* kSecurityEnclaveEnvVar = "ROS_SECURITY_ENCLAVE";    // e.g. /r4/bridge

// The security files are missing, unreadable, or refused by the vendor (bad signature,
// expired, subject not granted, wrong CA). what() is one line naming the file (or the
// variable) and the reason. A ConfigError, so mains map it to kSetupExitCode like the rest.
class SecurityError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

enum class SecurityStrategy {
  kEnforce,     // security asked for and files missing: SecurityError
  kPermissive,  // security asked for and the enclave's directory missing: plain participant
};
std::string_view to_string(SecurityStrategy strategy);

struct SecurityOptions {
  bool enabled = false;     // false: a plain participant; the paths are ignored
  std::string enclave;      // the enclave's name, e.g. "/r4/bridge"; for messages only
  // PEM files. identity_ca signs certificate; private_key is certificate's key.
  std::filesystem::path identity_ca;
  std::filesystem::path certificate;
  std::filesystem::path private_key;
  // permissions_ca signs governance and permissions, S/MIME (DDS-Security 9.4.1.2.3).
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;

  // When enabled: throws SecurityError naming the first file that is missing, unreadable or
  // wrong: certificate not issued by identity_ca or not valid now, key not the certificate's,
  // governance or permissions not signed by permissions_ca, permissions' validity not
  // containing now. The vendor checks the rest (subject granted, domain, topics) when the
  // participant is created.
  void Validate() const;

  // The files of `enclave` (absolute, "/r4/bridge") in an SROS2-layout keystore:
  // <keystore>/enclaves/<enclave>/{identity_ca.cert.pem, cert.pem, key.pem,
  // permissions_ca.cert.pem, governance.p7s, permissions.p7s}. enabled = true. Throws
  // SecurityError for an enclave name that is not absolute or climbs out ("..").
  static SecurityOptions ForEnclave(const std::filesystem::path& keystore,
                                    const std::string& enclave);

  // From ROS_SECURITY_ENABLE ("true": on; unset, empty or "false": off), ROS_SECURITY_STRATEGY
  // (Enforce, the default, or Permissive), ROS_SECURITY_KEYSTORE and ROS_SECURITY_ENCLAVE.
  // Enforce: a missing variable or enclave directory is a SecurityError. Permissive: a missing
  // enclave directory gives a plain participant (logged as a warning). A value outside the
  // allowed ones is a SecurityError naming the variable.
  static SecurityOptions FromEnvironment();
};

}  // namespace overwatch::dds
