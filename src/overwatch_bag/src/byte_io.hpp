#pragma once
// Little-endian encoding of MCAP's field types (uint8..uint64, String, Bytes, Map, Array) into
// a growing buffer, and bounds-checked decoding from a byte range. Decoding never reads past
// its range: a field that does not fit throws McapError naming the file offset.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "overwatch/bag/mcap_types.hpp"

namespace overwatch::bag::detail {

class ByteWriter {
 public:
  explicit ByteWriter(Bytes& out) : out_(out) {}

  void U8(std::uint8_t v) { out_.push_back(v); }
  void U16(std::uint16_t v) { Le(v, 2); }
  void U32(std::uint32_t v) { Le(v, 4); }
  void U64(std::uint64_t v) { Le(v, 8); }
  void Raw(const std::uint8_t* data, std::size_t size) { out_.insert(out_.end(), data, data + size); }
  void String(std::string_view s);          // uint32 length + bytes
  void StringMapField(const StringMap& m);  // uint32 byte length + (String, String)...
  void U16U64MapField(const std::map<ChannelId, std::uint64_t>& m);

  // Reserves a little-endian uint32/uint64 length to be filled by EndLength*().
  std::size_t BeginLength(std::size_t width);
  void EndLength(std::size_t at, std::size_t width);  // writes bytes since the field

  std::size_t size() const { return out_.size(); }

 private:
  void Le(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  Bytes& out_;
};

class ByteReader {
 public:
  // [data, data + size) is the range; base is the file offset of data (for errors).
  ByteReader(const std::uint8_t* data, std::size_t size, std::uint64_t base)
      : data_(data), size_(size), base_(base) {}

  std::uint8_t U8(const char* field);
  std::uint16_t U16(const char* field) { return static_cast<std::uint16_t>(Le(2, field)); }
  std::uint32_t U32(const char* field) { return static_cast<std::uint32_t>(Le(4, field)); }
  std::uint64_t U64(const char* field) { return Le(8, field); }
  std::string String(const char* field);
  StringMap StringMapField(const char* field);
  std::map<ChannelId, std::uint64_t> U16U64MapField(const char* field);
  // A uint32 (or uint64) length prefix and that many bytes: a sub-reader over them.
  ByteReader Sized32(const char* field);
  ByteReader Sized64(const char* field);
  // The next n bytes (a pointer into the range).
  const std::uint8_t* Take(std::uint64_t n, const char* field);
  // The rest of the range.
  const std::uint8_t* Rest(std::size_t* size);

  std::size_t remaining() const { return size_ - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }  // file offset of the next byte
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  std::uint64_t Le(int bytes, const char* field);
  void Need(std::uint64_t n, const char* field) const;

  const std::uint8_t* data_;
  std::size_t size_;
  std::uint64_t base_;
  std::size_t pos_ = 0;
};

}  // namespace overwatch::bag::detail
