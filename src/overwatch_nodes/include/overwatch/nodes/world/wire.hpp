#pragma once
// Byte-level encoding of the world IPC (docs/deployment.md, "World IPC"): fixed-width
// little-endian integers and IEEE-754 floats, length-prefixed byte strings. No alignment, no
// padding. Decoding never reads past the buffer: a short or oversized field throws WireError.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace overwatch::nodes::wire {

// A frame or field that does not decode: truncated, oversized, or of an unknown kind.
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Bytes = std::vector<std::uint8_t>;

// Appends fields to a growing buffer. Owns the buffer until Take().
class Encoder {
 public:
  Encoder() = default;
  // Starts empty in `reuse`'s storage (its capacity is kept: no allocation for a frame that fits).
  explicit Encoder(Bytes reuse) : buffer_(std::move(reuse)) { buffer_.clear(); }
  void U8(std::uint8_t v);
  void U32(std::uint32_t v);
  void I32(std::int32_t v);
  void I64(std::int64_t v);
  void F32(float v);
  void F64(double v);
  // A u32 length followed by the raw bytes.
  void Blob(const void* data, std::size_t size);
  void String(std::string_view s);
  Bytes Take();
  std::size_t size() const { return buffer_.size(); }

 private:
  void Raw(const void* data, std::size_t size);
  Bytes buffer_;
};

// Reads fields in order from a buffer it does not own; the buffer must outlive the Decoder.
class Decoder {
 public:
  Decoder(const std::uint8_t* data, std::size_t size);
  explicit Decoder(const Bytes& bytes) : Decoder(bytes.data(), bytes.size()) {}

  std::uint8_t U8();
  std::uint32_t U32();
  std::int32_t I32();
  std::int64_t I64();
  float F32();
  double F64();
  // A blob of at most max_size bytes; returns a view into the decoded buffer.
  std::string_view Blob(std::size_t max_size);
  std::string String(std::size_t max_size);
  std::size_t remaining() const { return size_ - offset_; }
  // Throws WireError when bytes are left over (a frame longer than its kind allows).
  void ExpectEnd() const;

 private:
  void Raw(void* out, std::size_t size);
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

}  // namespace overwatch::nodes::wire
