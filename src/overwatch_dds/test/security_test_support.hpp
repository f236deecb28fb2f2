#pragma once
// A DDS-Security keystore for the tests, made by deploy/keystore.sh (team r4, r5) in a temp
// dir once per test process and removed at exit; participant options for its enclaves.
#include <filesystem>
#include <string>
#include <vector>

#include "overwatch/dds/participant.hpp"

namespace overwatch::dds::test {

class TestKeystore {
 public:
  // The process's keystore (made on first use; a failure to make it fails the test run).
  static const TestKeystore& Shared();
  // Makes a keystore in dir with deploy/keystore.sh create and these extra arguments.
  // Returns the script's exit code.
  static int Create(const std::filesystem::path& dir, const std::vector<std::string>& args = {});

  const std::filesystem::path& dir() const { return dir_; }
  // Options(vendor, domain, enclave) with the enclave's security files.
  ParticipantOptions Options(Vendor vendor, int domain_id, const std::string& enclave) const;

  ~TestKeystore();

 private:
  TestKeystore();
  std::filesystem::path root_;  // the temp dir
  std::filesystem::path dir_;   // the keystore in it
};

}  // namespace overwatch::dds::test
