#pragma once
// Where McapReader reads from: a file (read piecewise, never whole) or bytes in memory (tests,
// fuzzing: no file needed).
#include <cstdint>
#include <filesystem>
#include <memory>

#include "overwatch/bag/mcap_types.hpp"

namespace overwatch::bag {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  // Replaces out with the size bytes at offset. Throws McapError when [offset, offset + size)
  // is not inside the source (the offset named is the requested one).
  virtual void Read(std::uint64_t offset, std::uint64_t size, Bytes& out) const = 0;
};

// Throws BagIoError (mcap_writer.hpp) when the file cannot be opened.
std::unique_ptr<ByteSource> OpenFileSource(const std::filesystem::path& file);
std::unique_ptr<ByteSource> MemorySource(Bytes bytes);

}  // namespace overwatch::bag
