#pragma once
// The errors of overwatch_dds. Vendor return codes (Fast DDS ReturnCode_t, Cyclone
// dds_return_t) become these exceptions inside overwatch_dds and nowhere else: one helper per
// vendor backend. Setup failures (UnknownVendorError, ConfigError, EntityError) are meant to be
// caught in main, printed as one line (what()) and turned into exit code kSetupExitCode.
#include <stdexcept>
#include <string>

namespace overwatch::dds {

inline constexpr int kSetupExitCode = 2;

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// OVERWATCH_DDS names no vendor.
class UnknownVendorError : public DdsError {
 public:
  using DdsError::DdsError;
};

// A vendor configuration file is missing, unreadable or rejected by the vendor. what() names
// the file and, when the vendor says, the offending key and value.
class ConfigError : public DdsError {
 public:
  using DdsError::DdsError;
};

// Creating a participant, topic, writer or reader failed.
class EntityError : public DdsError {
 public:
  using DdsError::DdsError;
};

// Writing or taking a sample failed (timeout, out of resources, entity gone).
class IoError : public DdsError {
 public:
  using DdsError::DdsError;
};

// A sample does not fit its IDL type, e.g. a string over its bound. Nothing was sent.
class InvalidSampleError : public DdsError {
 public:
  using DdsError::DdsError;
};

}  // namespace overwatch::dds
