#include "overwatch/nodes/world/wire.hpp"

#include <cstring>
#include <limits>

namespace overwatch::nodes::wire {
namespace {
// The encoding is little-endian; this build only targets little-endian hosts.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "world IPC assumes a little-endian host");
static_assert(std::numeric_limits<double>::is_iec559 && std::numeric_limits<float>::is_iec559,
              "world IPC assumes IEEE-754 floats");
}  // namespace

void Encoder::Raw(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  buffer_.insert(buffer_.end(), p, p + size);
}

void Encoder::U8(std::uint8_t v) { buffer_.push_back(v); }
void Encoder::U32(std::uint32_t v) { Raw(&v, sizeof v); }
void Encoder::I32(std::int32_t v) { Raw(&v, sizeof v); }
void Encoder::I64(std::int64_t v) { Raw(&v, sizeof v); }
void Encoder::F32(float v) { Raw(&v, sizeof v); }
void Encoder::F64(double v) { Raw(&v, sizeof v); }

void Encoder::Blob(const void* data, std::size_t size) {
  if (size > std::numeric_limits<std::uint32_t>::max()) {
    throw WireError("blob of " + std::to_string(size) + " bytes does not fit a u32 length");
  }
  U32(static_cast<std::uint32_t>(size));
  Raw(data, size);
}

void Encoder::String(std::string_view s) { Blob(s.data(), s.size()); }

Bytes Encoder::Take() { return std::move(buffer_); }

Decoder::Decoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

void Decoder::Raw(void* out, std::size_t size) {
  if (size > remaining()) {
    throw WireError("truncated field: need " + std::to_string(size) + " bytes, " +
                    std::to_string(remaining()) + " left");
  }
  std::memcpy(out, data_ + offset_, size);
  offset_ += size;
}

std::uint8_t Decoder::U8() {
  std::uint8_t v;
  Raw(&v, sizeof v);
  return v;
}

std::uint32_t Decoder::U32() {
  std::uint32_t v;
  Raw(&v, sizeof v);
  return v;
}

std::int32_t Decoder::I32() {
  std::int32_t v;
  Raw(&v, sizeof v);
  return v;
}

std::int64_t Decoder::I64() {
  std::int64_t v;
  Raw(&v, sizeof v);
  return v;
}

float Decoder::F32() {
  float v;
  Raw(&v, sizeof v);
  return v;
}

double Decoder::F64() {
  double v;
  Raw(&v, sizeof v);
  return v;
}

std::string_view Decoder::Blob(std::size_t max_size) {
  const std::uint32_t size = U32();
  if (size > max_size || size > remaining()) {
    throw WireError("blob of " + std::to_string(size) + " bytes exceeds the limit (" +
                    std::to_string(max_size) + ") or the frame");
  }
  std::string_view view(reinterpret_cast<const char*>(data_ + offset_), size);
  offset_ += size;
  return view;
}

std::string Decoder::String(std::size_t max_size) { return std::string(Blob(max_size)); }

void Decoder::ExpectEnd() const {
  if (remaining() != 0) {
    throw WireError(std::to_string(remaining()) + " unexpected trailing bytes");
  }
}

}  // namespace overwatch::nodes::wire
