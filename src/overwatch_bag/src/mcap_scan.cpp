// McapReader: the linear scan of the data section (files without a usable summary, e.g. from a
// killed recorder) and reading one data block.
#include <algorithm>
#include <string>

#include "chunk_records.hpp"
#include "compression.hpp"
#include "overwatch/bag/mcap_reader.hpp"
#include "records.hpp"

namespace overwatch::bag {

namespace {

using detail::ByteReader;
using detail::kRecordPrefix;
using detail::RecordView;

// Messages outside chunks are grouped into blocks of about this many bytes (bounded memory).
constexpr std::uint64_t kLooseBlockBytes = 4u << 20;

// The channel id and log time of a Message record, without copying its data.
std::pair<ChannelId, Timestamp> MessageKey(const RecordView& record) {
  ByteReader r = record.Content();
  const ChannelId channel = r.U16("message channel_id");
  r.U32("message sequence");
  const Timestamp log_time = r.U64("message log_time");
  r.U64("message publish_time");
  return {channel, log_time};
}

void Extend(DataBlock& block, ChannelId channel, Timestamp t, bool first) {
  block.start_time = first ? t : std::min(block.start_time, t);
  block.end_time = first ? t : std::max(block.end_time, t);
  block.channels.insert(channel);
}

}  // namespace

void McapReader::Scan() {
  schemas_.clear();
  channels_.clear();
  blocks_.clear();
  metadata_indexes_.clear();
  stats_ = Statistics{};
  indexed_ = false;

  const std::uint64_t size = source_->size();
  Bytes bytes;
  source_->Read(0, data_start_, bytes);
  std::uint32_t crc = detail::Crc32(0, bytes.data(), bytes.size());
  Bytes scratch;
  DataBlock loose;  // the open run of messages outside chunks, when has_loose
  bool has_loose = false;
  bool any_message = false;
  auto close_loose = [&] {
    if (has_loose) blocks_.push_back(loose);
    has_loose = false;
  };
  auto count = [&](ChannelId channel, Timestamp t) {
    stats_.message_start_time = any_message ? std::min(stats_.message_start_time, t) : t;
    stats_.message_end_time = any_message ? std::max(stats_.message_end_time, t) : t;
    any_message = true;
    ++stats_.message_count;
    ++stats_.channel_message_counts[channel];
  };

  std::uint64_t pos = data_start_;
  while (pos < size) {
    const std::uint64_t left = size - pos;
    Bytes prefix_bytes;
    if (left < kRecordPrefix) {
      truncation_ = Truncation{pos, left, "a partial record prefix of " + std::to_string(left) + " bytes"};
      break;
    }
    source_->Read(pos, kRecordPrefix, prefix_bytes);
    ByteReader prefix(prefix_bytes.data(), prefix_bytes.size(), pos);
    const auto op = static_cast<Opcode>(prefix.U8("opcode"));
    const std::uint64_t length = prefix.U64("record length");
    if (length > left - kRecordPrefix) {
      truncation_ = Truncation{pos, left, "truncated " + std::string(to_string(op)) +
                                              " record: length " + std::to_string(length) + ", " +
                                              std::to_string(left - kRecordPrefix) + " bytes left"};
      break;
    }
    if (op == Opcode::kFooter) break;  // a file without Data End
    source_->Read(pos, kRecordPrefix + length, bytes);
    RecordView record{static_cast<std::uint8_t>(op), pos, bytes.data() + kRecordPrefix, length};
    if (op == Opcode::kDataEnd) {
      const std::uint32_t expected = detail::ParseDataEnd(record.Content());
      if (expected != 0 && expected != crc) {
        throw McapError(pos, "data section CRC " + std::to_string(crc) + ", Data End says " +
                                 std::to_string(expected));
      }
      break;
    }
    crc = detail::Crc32(crc, bytes.data(), bytes.size());
    switch (op) {
      case Opcode::kHeader: throw McapError(pos, "a second Header record");
      case Opcode::kSchema: AddSchema(detail::ParseSchema(record.Content()), pos); break;
      case Opcode::kChannel: AddChannel(detail::ParseChannel(record.Content()), pos); break;
      case Opcode::kMessage: {
        const auto [channel, t] = MessageKey(record);
        if (channels_.count(channel) == 0) {
          throw McapError(pos, "message on unknown channel " + std::to_string(channel));
        }
        count(channel, t);
        const bool first = !has_loose;
        if (first) {
          loose = DataBlock{false, pos, 0, t, t, {}, "", 0};
          has_loose = true;
        }
        Extend(loose, channel, t, first);
        loose.length = pos + record.record_length() - loose.offset;
        if (loose.length >= kLooseBlockBytes) close_loose();
        break;
      }
      case Opcode::kChunk: {
        close_loose();
        DataBlock block{true, pos, record.record_length(), 0, 0, {}, "", 0};
        bool first = true;
        detail::ForEachChunkRecord(record.content, length, pos + kRecordPrefix, scratch,
                                   [&](const RecordView& inner) {
          switch (static_cast<Opcode>(inner.opcode)) {
            case Opcode::kSchema: AddSchema(detail::ParseSchema(inner.Content()), inner.offset); break;
            case Opcode::kChannel: AddChannel(detail::ParseChannel(inner.Content()), inner.offset); break;
            default: {
              const auto [channel, t] = MessageKey(inner);
              if (channels_.count(channel) == 0) {
                throw McapError(inner.offset, "message on unknown channel " + std::to_string(channel));
              }
              count(channel, t);
              Extend(block, channel, t, first);
              first = false;
            }
          }
        });
        const auto chunk = detail::ParseChunk(record.Content());
        block.compression = chunk.compression;
        block.uncompressed_size = chunk.uncompressed_size;
        blocks_.push_back(std::move(block));
        ++stats_.chunk_count;
        break;
      }
      case Opcode::kMetadata:
        metadata_indexes_.push_back(
            MetadataIndex{pos, record.record_length(), detail::ParseMetadata(record.Content()).name});
        ++stats_.metadata_count;
        break;
      case Opcode::kAttachment: ++stats_.attachment_count; break;
      default: break;  // message indexes, unknown opcodes
    }
    pos += record.record_length();
  }
  close_loose();
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
}

std::vector<Message> McapReader::ReadBlock(const DataBlock& block, McapReaderBuffers& buffers) const {
  Bytes& bytes = buffers.file;
  source_->Read(block.offset, block.length, bytes);
  std::vector<Message> out;
  auto take = [&](const RecordView& r) {
    Message m = detail::ParseMessage(r.Content());
    ChannelOf(m, r.offset);
    out.push_back(std::move(m));
  };
  ByteReader records(bytes.data(), bytes.size(), block.offset);
  RecordView record;
  if (block.is_chunk) {
    if (!detail::NextRecord(records, &record) ||
        record.opcode != static_cast<std::uint8_t>(Opcode::kChunk) || records.remaining() != 0) {
      throw McapError(block.offset, "the chunk index points at no Chunk record of its length");
    }
    detail::ForEachChunkRecord(record.content, record.size, record.offset + kRecordPrefix, buffers.chunk,
                               [&](const RecordView& inner) {
      if (inner.opcode == static_cast<std::uint8_t>(Opcode::kMessage)) take(inner);
    });
    return out;
  }
  while (detail::NextRecord(records, &record)) {
    if (record.opcode == static_cast<std::uint8_t>(Opcode::kMessage)) take(record);
  }
  return out;
}

}  // namespace overwatch::bag
