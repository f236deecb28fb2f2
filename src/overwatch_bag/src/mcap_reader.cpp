// McapReader: opening, the header, the footer and the summary section.
#include "overwatch/bag/mcap_reader.hpp"

#include <algorithm>
#include <string>

#include "compression.hpp"
#include "records.hpp"

namespace overwatch::bag {

namespace {

using detail::ByteReader;
using detail::kFooterRecord;
using detail::kRecordPrefix;
using detail::RecordView;

constexpr std::uint64_t kMagicSize = kMagic.size();

bool IsMagic(const Bytes& b, std::size_t at) {
  return b.size() >= at + kMagicSize && std::equal(kMagic.begin(), kMagic.end(), b.begin() + static_cast<std::ptrdiff_t>(at));
}

DataBlock BlockOf(const ChunkIndex& c) {
  DataBlock b;
  b.is_chunk = true;
  b.offset = c.chunk_start_offset;
  b.length = c.chunk_length;
  b.start_time = c.message_start_time;
  b.end_time = c.message_end_time;
  for (const auto& [channel, offset] : c.message_index_offsets) b.channels.insert(channel);
  b.compression = c.compression;
  b.uncompressed_size = c.uncompressed_size;
  return b;
}

}  // namespace

McapReader McapReader::Open(const std::filesystem::path& file) {
  return McapReader(OpenFileSource(file));
}

McapReader McapReader::ParseFrom(Bytes bytes) { return McapReader(MemorySource(std::move(bytes))); }

McapReader::McapReader(std::unique_ptr<ByteSource> source) : source_(std::move(source)) {
  ReadHeader();
  if (!ReadSummary()) Scan();
}

void McapReader::ReadHeader() {
  const std::uint64_t size = source_->size();
  Bytes start;
  source_->Read(0, std::min<std::uint64_t>(size, kMagicSize + kRecordPrefix), start);
  if (!IsMagic(start, 0)) throw McapError(0, "not an MCAP file (no MCAP0 magic)");
  if (start.size() < kMagicSize + kRecordPrefix) {
    throw McapError(kMagicSize, "truncated before the end of the header record");
  }
  ByteReader prefix(start.data() + kMagicSize, kRecordPrefix, kMagicSize);
  const auto opcode = prefix.U8("opcode");
  const auto length = prefix.U64("header length");
  if (opcode != static_cast<std::uint8_t>(Opcode::kHeader)) {
    throw McapError(kMagicSize, "the first record is not a Header (opcode " +
                                    std::to_string(opcode) + ")");
  }
  const std::uint64_t content_at = kMagicSize + kRecordPrefix;
  if (length > size - content_at) {
    throw McapError(kMagicSize, "truncated Header record: length " + std::to_string(length));
  }
  Bytes content;
  source_->Read(content_at, length, content);
  header_ = detail::ParseHeader(ByteReader(content.data(), content.size(), content_at));
  data_start_ = content_at + length;
}

bool McapReader::ReadSummary() {
  const std::uint64_t size = source_->size();
  if (size < data_start_ + kFooterRecord + kMagicSize) return false;
  const std::uint64_t footer_at = size - kFooterRecord - kMagicSize;
  Bytes tail;
  source_->Read(footer_at, kFooterRecord + kMagicSize, tail);
  if (!IsMagic(tail, kFooterRecord)) return false;
  ByteReader prefix(tail.data(), kRecordPrefix, footer_at);
  if (prefix.U8("opcode") != static_cast<std::uint8_t>(Opcode::kFooter) ||
      prefix.U64("footer length") != detail::kFooterContent) {
    return false;  // ends with magic but no footer before it: scan
  }
  const Footer footer =
      detail::ParseFooter(ByteReader(tail.data() + kRecordPrefix, detail::kFooterContent,
                                     footer_at + kRecordPrefix));
  if (footer.summary_start == 0) return false;
  if (footer.summary_start < data_start_ || footer.summary_start > footer_at) {
    throw McapError(footer_at, "footer summary_start " + std::to_string(footer.summary_start) +
                                   " is outside the data");
  }
  Bytes summary;
  source_->Read(footer.summary_start, footer_at - footer.summary_start, summary);
  if (footer.summary_crc != 0) {
    std::uint32_t crc = detail::Crc32(0, summary.data(), summary.size());
    crc = detail::Crc32(crc, tail.data(), kFooterRecord - 4);
    if (crc != footer.summary_crc) {
      throw McapError(footer_at, "summary CRC " + std::to_string(crc) + ", the footer says " +
                                     std::to_string(footer.summary_crc));
    }
  }
  bool has_statistics = false;
  ByteReader records(summary.data(), summary.size(), footer.summary_start);
  RecordView record;
  while (detail::NextRecord(records, &record)) {
    const auto op = static_cast<Opcode>(record.opcode);
    switch (op) {
      case Opcode::kSchema: AddSchema(detail::ParseSchema(record.Content()), record.offset); break;
      case Opcode::kChannel: AddChannel(detail::ParseChannel(record.Content()), record.offset); break;
      case Opcode::kStatistics:
        stats_ = detail::ParseStatistics(record.Content());
        has_statistics = true;
        break;
      case Opcode::kChunkIndex: {
        const ChunkIndex c = detail::ParseChunkIndex(record.Content());
        if (c.chunk_start_offset < data_start_ || c.chunk_length > footer.summary_start ||
            c.chunk_start_offset > footer.summary_start - c.chunk_length) {
          throw McapError(record.offset, "chunk index points outside the data section (chunk at " +
                                             std::to_string(c.chunk_start_offset) + ", length " +
                                             std::to_string(c.chunk_length) + ")");
        }
        blocks_.push_back(BlockOf(c));
        break;
      }
      case Opcode::kMetadataIndex:
        metadata_indexes_.push_back(detail::ParseMetadataIndex(record.Content()));
        break;
      case Opcode::kSummaryOffset:
      case Opcode::kAttachmentIndex: break;  // not needed: everything is read once
      case Opcode::kHeader:
      case Opcode::kFooter:
      case Opcode::kMessage:
      case Opcode::kChunk:
      case Opcode::kMessageIndex:
      case Opcode::kAttachment:
      case Opcode::kMetadata:
      case Opcode::kDataEnd:
        throw McapError(record.offset, std::string(to_string(op)) + " record in the summary section");
      default: break;  // unknown opcodes: skipped
    }
  }
  // Messages outside chunks are not indexed: the summary does not locate them.
  if (!has_statistics || (blocks_.empty() && stats_.message_count > 0)) return false;
  indexed_ = true;
  return true;
}

void McapReader::AddSchema(const Schema& s, std::uint64_t offset) {
  if (s.id == 0) return;  // invalid by the spec: ignored
  const auto [it, added] = schemas_.emplace(s.id, s);
  if (!added && (it->second.name != s.name || it->second.encoding != s.encoding ||
                 it->second.data != s.data)) {
    throw McapError(offset, "schema " + std::to_string(s.id) + " defined twice, differently");
  }
}

void McapReader::AddChannel(const Channel& c, std::uint64_t offset) {
  if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0) {
    throw McapError(offset, "channel " + std::to_string(c.id) + " (" + c.topic +
                                ") names unknown schema " + std::to_string(c.schema_id));
  }
  const auto [it, added] = channels_.emplace(c.id, c);
  if (!added && (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
                 it->second.message_encoding != c.message_encoding ||
                 it->second.metadata != c.metadata)) {
    throw McapError(offset, "channel " + std::to_string(c.id) + " defined twice, differently");
  }
}

const Channel& McapReader::ChannelOf(const Message& m, std::uint64_t offset) const {
  const auto it = channels_.find(m.channel_id);
  if (it == channels_.end()) {
    throw McapError(offset, "message on unknown channel " + std::to_string(m.channel_id));
  }
  return it->second;
}

std::vector<Metadata> McapReader::ReadMetadata() const {
  std::vector<Metadata> out;
  Bytes record;
  for (const auto& index : metadata_indexes_) {
    if (index.length < kRecordPrefix) throw McapError(index.offset, "metadata index length too short");
    source_->Read(index.offset, index.length, record);
    ByteReader r(record.data(), record.size(), index.offset);
    RecordView view;
    if (!detail::NextRecord(r, &view) || view.opcode != static_cast<std::uint8_t>(Opcode::kMetadata)) {
      throw McapError(index.offset, "metadata index points at no Metadata record");
    }
    out.push_back(detail::ParseMetadata(view.Content()));
  }
  return out;
}

}  // namespace overwatch::bag
