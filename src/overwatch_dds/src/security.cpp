#include "overwatch/dds/security.hpp"

#include <cstdlib>
#include <fstream>
#include <optional>
#include <utility>

#include <spdlog/spdlog.h>

#include "security_files.hpp"

namespace overwatch::dds {

namespace {

// The variable's value; nullopt when unset or empty.
std::optional<std::string> Env(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

bool EnabledFromEnvironment() {
  const auto value = Env(kSecurityEnableEnvVar);
  if (!value || *value == "false") return false;
  if (*value == "true") return true;
  throw SecurityError(std::string(kSecurityEnableEnvVar) + "='" + *value +
                      "': allowed true, false");
}

SecurityStrategy StrategyFromEnvironment() {
  const auto value = Env(kSecurityStrategyEnvVar);
  if (!value || *value == "Enforce") return SecurityStrategy::kEnforce;
  if (*value == "Permissive") return SecurityStrategy::kPermissive;
  throw SecurityError(std::string(kSecurityStrategyEnvVar) + "='" + *value +
                      "': allowed Enforce, Permissive");
}

std::string Required(const char* name) {
  auto value = Env(name);
  if (!value) {
    throw SecurityError(std::string(name) + " is not set (" + kSecurityEnableEnvVar +
                        "=true and strategy Enforce need it)");
  }
  return std::move(*value);
}

void RequireReadable(const std::filesystem::path& file, std::string_view what,
                     const std::string& enclave) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw SecurityError(file.string() + ": no such file (" + std::string(what) + " of enclave " +
                        enclave + ")");
  }
  if (!std::ifstream(file).good()) {
    throw SecurityError(file.string() + ": cannot be read (" + std::string(what) +
                        " of enclave " + enclave + ")");
  }
}

}  // namespace

std::string_view to_string(SecurityStrategy strategy) {
  switch (strategy) {
    case SecurityStrategy::kEnforce: return "Enforce";
    case SecurityStrategy::kPermissive: return "Permissive";
  }
  return "unknown";
}

void SecurityOptions::Validate() const {
  if (!enabled) return;
  RequireReadable(identity_ca, "identity CA certificate", enclave);
  RequireReadable(certificate, "identity certificate", enclave);
  RequireReadable(private_key, "private key", enclave);
  RequireReadable(permissions_ca, "permissions CA certificate", enclave);
  RequireReadable(governance, "signed governance", enclave);
  RequireReadable(permissions, "signed permissions", enclave);
  detail::CheckSecurityFileContents(*this);
}

SecurityOptions SecurityOptions::ForEnclave(const std::filesystem::path& keystore,
                                            const std::string& enclave) {
  const std::filesystem::path name(enclave);
  bool climbs = false;
  for (const auto& part : name) climbs = climbs || part == "..";
  if (enclave.size() < 2 || enclave.front() != '/' || climbs) {
    throw SecurityError(std::string(kSecurityEnclaveEnvVar) + "='" + enclave +
                        "': expected an absolute enclave name such as /r4/bridge");
  }
  const std::filesystem::path dir = keystore / "enclaves" / name.relative_path();
  SecurityOptions options;
  options.enabled = true;
  options.enclave = enclave;
  options.identity_ca = dir / "identity_ca.cert.pem";
  options.certificate = dir / "cert.pem";
  options.private_key = dir / "key.pem";
  options.permissions_ca = dir / "permissions_ca.cert.pem";
  options.governance = dir / "governance.p7s";
  options.permissions = dir / "permissions.p7s";
  return options;
}

SecurityOptions SecurityOptions::FromEnvironment() {
  if (!EnabledFromEnvironment()) return {};
  const SecurityStrategy strategy = StrategyFromEnvironment();
  const auto keystore = Env(kSecurityKeystoreEnvVar);
  const auto enclave = Env(kSecurityEnclaveEnvVar);
  if (strategy == SecurityStrategy::kPermissive && (!keystore || !enclave)) {
    spdlog::warn("DDS-Security: {} or {} not set; strategy Permissive: running without security",
                 kSecurityKeystoreEnvVar, kSecurityEnclaveEnvVar);
    return {};
  }
  SecurityOptions options =
      ForEnclave(Required(kSecurityKeystoreEnvVar), Required(kSecurityEnclaveEnvVar));
  const std::filesystem::path dir = options.certificate.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    if (strategy == SecurityStrategy::kPermissive) {
      spdlog::warn("DDS-Security: {}: no such enclave; strategy Permissive: running without "
                   "security", dir.string());
      return {};
    }
    throw SecurityError(dir.string() + ": no such enclave directory (" + kSecurityKeystoreEnvVar +
                        " + " + kSecurityEnclaveEnvVar + ", strategy Enforce)");
  }
  return options;
}

}  // namespace overwatch::dds
