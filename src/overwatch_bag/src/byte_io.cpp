#include "byte_io.hpp"

namespace overwatch::bag::detail {

void ByteWriter::String(std::string_view s) {
  U32(static_cast<std::uint32_t>(s.size()));
  Raw(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

void ByteWriter::StringMapField(const StringMap& m) {
  const std::size_t at = BeginLength(4);
  for (const auto& [key, value] : m) {
    String(key);
    String(value);
  }
  EndLength(at, 4);
}

void ByteWriter::U16U64MapField(const std::map<ChannelId, std::uint64_t>& m) {
  const std::size_t at = BeginLength(4);
  for (const auto& [key, value] : m) {
    U16(key);
    U64(value);
  }
  EndLength(at, 4);
}

std::size_t ByteWriter::BeginLength(std::size_t width) {
  const std::size_t at = out_.size();
  out_.resize(out_.size() + width, 0);
  return at;
}

void ByteWriter::EndLength(std::size_t at, std::size_t width) {
  const std::uint64_t length = out_.size() - at - width;
  for (std::size_t i = 0; i < width; ++i) out_[at + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

void ByteReader::Fail(const std::string& problem) const { throw McapError(offset(), problem); }

void ByteReader::Need(std::uint64_t n, const char* field) const {
  if (n > remaining()) {
    Fail(std::string(field) + ": needs " + std::to_string(n) + " bytes, " +
         std::to_string(remaining()) + " left in its record");
  }
}

std::uint64_t ByteReader::Le(int bytes, const char* field) {
  Need(static_cast<std::uint64_t>(bytes), field);
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
  pos_ += static_cast<std::size_t>(bytes);
  return v;
}

std::uint8_t ByteReader::U8(const char* field) { return static_cast<std::uint8_t>(Le(1, field)); }

const std::uint8_t* ByteReader::Take(std::uint64_t n, const char* field) {
  Need(n, field);
  const std::uint8_t* at = data_ + pos_;
  pos_ += static_cast<std::size_t>(n);
  return at;
}

const std::uint8_t* ByteReader::Rest(std::size_t* size) {
  *size = remaining();
  const std::uint8_t* at = data_ + pos_;
  pos_ = size_;
  return at;
}

std::string ByteReader::String(const char* field) {
  const std::uint32_t n = U32(field);
  const std::uint8_t* at = Take(n, field);
  return std::string(reinterpret_cast<const char*>(at), n);
}

ByteReader ByteReader::Sized32(const char* field) {
  const std::uint32_t n = U32(field);
  const std::uint64_t base = offset();
  return ByteReader(Take(n, field), n, base);
}

ByteReader ByteReader::Sized64(const char* field) {
  const std::uint64_t n = U64(field);
  const std::uint64_t base = offset();
  const std::uint8_t* at = Take(n, field);
  return ByteReader(at, static_cast<std::size_t>(n), base);
}

StringMap ByteReader::StringMapField(const char* field) {
  ByteReader entries = Sized32(field);
  StringMap m;
  while (entries.remaining() > 0) {
    std::string key = entries.String(field);
    m[std::move(key)] = entries.String(field);
  }
  return m;
}

std::map<ChannelId, std::uint64_t> ByteReader::U16U64MapField(const char* field) {
  ByteReader entries = Sized32(field);
  std::map<ChannelId, std::uint64_t> m;
  while (entries.remaining() > 0) {
    const ChannelId key = entries.U16(field);
    m[key] = entries.U64(field);
  }
  return m;
}

}  // namespace overwatch::bag::detail
