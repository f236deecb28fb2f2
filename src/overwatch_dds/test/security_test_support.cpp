#include "security_test_support.hpp"

#include <stdlib.h>

#include <cstdlib>
#include <stdexcept>

#include "test_support.hpp"

namespace overwatch::dds::test {

namespace {

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

int TestKeystore::Create(const std::filesystem::path& dir, const std::vector<std::string>& args) {
  std::string command = Quoted(OVERWATCH_DDS_KEYSTORE_SH) + " create " + Quoted(dir.string());
  for (const auto& a : args) command += " " + Quoted(a);
  const int status = std::system((command + " >/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TestKeystore::TestKeystore() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "overwatch_dds_ks.XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp " + pattern);
  root_ = pattern;
  dir_ = root_ / "keystore";
  if (Create(dir_, {"--team", "r4,r5", "--days", "2"}) != 0) {
    throw std::runtime_error("deploy/keystore.sh create " + dir_.string() + " failed");
  }
}

TestKeystore::~TestKeystore() {
  std::error_code ec;
  std::filesystem::remove_all(root_, ec);
}

const TestKeystore& TestKeystore::Shared() {
  static const TestKeystore keystore;
  return keystore;
}

ParticipantOptions TestKeystore::Options(Vendor vendor, int domain_id,
                                         const std::string& enclave) const {
  ParticipantOptions o = test::Options(vendor, domain_id, "secure" + enclave);
  o.security = SecurityOptions::ForEnclave(dir_, enclave);
  return o;
}

}  // namespace overwatch::dds::test
