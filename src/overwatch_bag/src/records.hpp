#pragma once
// Encoding and parsing of whole MCAP records: <opcode u8><content length u64><content>.
// Encode*() appends a complete record to a buffer. Parse*() reads the content of a record of
// that opcode; fields added by later minor revisions of the spec (after the known ones) are
// ignored, as the spec asks. Malformed content throws McapError.
#include <cstdint>

#include "byte_io.hpp"
#include "overwatch/bag/mcap_types.hpp"

namespace overwatch::bag::detail {

inline constexpr std::uint64_t kRecordPrefix = 9;  // opcode + content length
inline constexpr std::uint64_t kFooterContent = 20;
inline constexpr std::uint64_t kFooterRecord = kRecordPrefix + kFooterContent;

// One record inside a byte range; content points into the range.
struct RecordView {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // file offset of the opcode byte
  const std::uint8_t* content = nullptr;
  std::uint64_t size = 0;    // content length
  std::uint64_t record_length() const { return kRecordPrefix + size; }
  ByteReader Content() const {
    return ByteReader(content, static_cast<std::size_t>(size), offset + kRecordPrefix);
  }
};

// The next record of reader's range; false when the range is empty. A record that does not fit
// in the range throws McapError ("truncated").
bool NextRecord(ByteReader& reader, RecordView* record);

void EncodeHeader(Bytes& out, const Header& h);
void EncodeFooter(Bytes& out, const Footer& f);
void EncodeSchema(Bytes& out, const Schema& s);
void EncodeChannel(Bytes& out, const Channel& c);
void EncodeMessage(Bytes& out, ChannelId channel, std::uint32_t sequence, Timestamp log_time,
                   Timestamp publish_time, const std::uint8_t* data, std::size_t size);
// The chunk's records field is written by the caller after this prefix (it may be large).
void EncodeChunkPrefix(Bytes& out, Timestamp start, Timestamp end, std::uint64_t uncompressed_size,
                       std::uint32_t uncompressed_crc, std::string_view compression,
                       std::uint64_t records_size);
void EncodeMessageIndex(Bytes& out, ChannelId channel,
                        const std::vector<std::pair<Timestamp, std::uint64_t>>& entries);
void EncodeChunkIndex(Bytes& out, const ChunkIndex& c);
void EncodeStatistics(Bytes& out, const Statistics& s);
void EncodeMetadata(Bytes& out, const Metadata& m);
void EncodeMetadataIndex(Bytes& out, const MetadataIndex& m);
void EncodeSummaryOffset(Bytes& out, const SummaryOffset& s);
void EncodeDataEnd(Bytes& out, std::uint32_t data_section_crc);

Header ParseHeader(ByteReader r);
Footer ParseFooter(ByteReader r);
Schema ParseSchema(ByteReader r);
Channel ParseChannel(ByteReader r);
// data is copied; offset() of the reader before data is where the payload starts.
Message ParseMessage(ByteReader r);

struct ChunkRecord {
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  const std::uint8_t* records = nullptr;  // compressed bytes, into the parsed range
  std::uint64_t records_size = 0;
  std::uint64_t records_offset = 0;       // file offset of the records field
};
ChunkRecord ParseChunk(ByteReader r);

std::vector<std::pair<Timestamp, std::uint64_t>> ParseMessageIndexEntries(ByteReader r,
                                                                          ChannelId* channel);
ChunkIndex ParseChunkIndex(ByteReader r);
Statistics ParseStatistics(ByteReader r);
Metadata ParseMetadata(ByteReader r);
MetadataIndex ParseMetadataIndex(ByteReader r);
SummaryOffset ParseSummaryOffset(ByteReader r);
std::uint32_t ParseDataEnd(ByteReader r);

}  // namespace overwatch::bag::detail
