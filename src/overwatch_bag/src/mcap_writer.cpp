#include "overwatch/bag/mcap_writer.hpp"

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <utility>
#include <stdexcept>

#include "compression.hpp"
#include "records.hpp"

namespace overwatch::bag {

namespace {

using detail::ByteWriter;

std::string LibraryString(const std::string& library) {
  return library.empty() ? std::string("overwatch_bag") : library;
}

}  // namespace

void McapWriterOptions::Validate() const {
  if (zstd_level < 1 || zstd_level > 19) {
    throw std::invalid_argument("zstd_level: " + std::to_string(zstd_level) +
                                " (allowed: 1 to 19)");
  }
  if (chunk_size < 1024 || chunk_size > (256u << 20)) {
    throw std::invalid_argument("chunk_size: " + std::to_string(chunk_size) +
                                " bytes (allowed: 1024 to 268435456)");
  }
}

McapWriter::McapWriter(const std::filesystem::path& file, McapWriterOptions options)
    : file_(file), options_(std::move(options)) {
  options_.Validate();
  out_.reset(std::fopen(file_.c_str(), "wb"));
  if (!out_) Fail("cannot create");
  Bytes start(kMagic.begin(), kMagic.end());
  detail::EncodeHeader(start, Header{options_.profile, LibraryString(options_.library)});
  Emit(start);
  Flush();
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): documented
  }
}

void McapWriter::Fail(const std::string& what) const {
  throw BagIoError(file_.string() + ": " + what + (errno != 0 ? std::string(": ") + std::strerror(errno) : ""));
}

void McapWriter::Emit(const Bytes& bytes, bool data_section) {
  if (bytes.empty()) return;
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), out_.get()) != bytes.size()) Fail("write failed");
  if (data_section) data_crc_ = detail::Crc32(data_crc_, bytes.data(), bytes.size());
  position_ += bytes.size();
}

void McapWriter::Flush() {
  errno = 0;
  if (std::fflush(out_.get()) != 0) Fail("flush failed");
}

SchemaId McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                               const Bytes& data) {
  if (closed_) throw std::logic_error("McapWriter::AddSchema after Close");
  if (schemas_.size() >= 0xFFFF) throw std::invalid_argument("more than 65535 schemas");
  Schema s{static_cast<SchemaId>(schemas_.size() + 1), name, encoding, data};
  Bytes record;
  detail::EncodeSchema(record, s);
  Emit(record);
  Flush();
  schemas_.push_back(std::move(s));
  ++stats_.schema_count;
  return schemas_.back().id;
}

ChannelId McapWriter::AddChannel(const std::string& topic, const std::string& message_encoding,
                                 SchemaId schema_id, const StringMap& metadata) {
  if (closed_) throw std::logic_error("McapWriter::AddChannel after Close");
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("channel " + topic + ": unknown schema id " +
                                std::to_string(schema_id));
  }
  if (channels_.size() >= 0xFFFF) throw std::invalid_argument("more than 65535 channels");
  // Ids from 1: some readers treat channel 0 as unset.
  Channel c{static_cast<ChannelId>(channels_.size() + 1), schema_id, topic, message_encoding,
            metadata};
  Bytes record;
  detail::EncodeChannel(record, c);
  Emit(record);
  Flush();
  stats_.channel_message_counts[c.id] = 0;
  channels_.push_back(std::move(c));
  ++stats_.channel_count;
  return channels_.back().id;
}

void McapWriter::Write(ChannelId channel, std::uint32_t sequence, Timestamp log_time,
                       Timestamp publish_time, const std::uint8_t* data, std::size_t size) {
  if (closed_) throw std::logic_error("McapWriter::Write after Close");
  if (channel == 0 || channel > channels_.size()) {
    throw std::invalid_argument("unknown channel id " + std::to_string(channel));
  }
  if (chunk_index_entries_.empty()) {
    chunk_start_ = log_time;
    chunk_end_ = log_time;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_entries_[channel].emplace_back(log_time, chunk_.size());
  detail::EncodeMessage(chunk_, channel, sequence, log_time, publish_time, data, size);

  if (stats_.message_count == 0) {
    stats_.message_start_time = log_time;
    stats_.message_end_time = log_time;
  }
  stats_.message_start_time = std::min(stats_.message_start_time, log_time);
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel];
  if (chunk_.size() >= options_.chunk_size) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (closed_ || chunk_index_entries_.empty()) return;
  const std::uint32_t crc = detail::Crc32(0, chunk_.data(), chunk_.size());
  const bool compress = options_.compression != Compression::kNone;
  if (compress) {
    detail::Compress(options_.compression, options_.zstd_level, chunk_.data(), chunk_.size(),
                     compressed_);
  }
  const Bytes& records = compress ? compressed_ : chunk_;  // no copy when uncompressed
  ChunkIndex index;
  index.message_start_time = chunk_start_;
  index.message_end_time = chunk_end_;
  index.chunk_start_offset = position_;
  index.compression = std::string(WireName(options_.compression));
  index.compressed_size = records.size();
  index.uncompressed_size = chunk_.size();

  scratch_.clear();
  detail::EncodeChunkPrefix(scratch_, chunk_start_, chunk_end_, chunk_.size(), crc,
                            index.compression, records.size());
  Emit(scratch_);
  Emit(records);
  index.chunk_length = position_ - index.chunk_start_offset;

  scratch_.clear();
  for (const auto& [channel, entries] : chunk_index_entries_) {
    index.message_index_offsets[channel] = position_ + scratch_.size();
    detail::EncodeMessageIndex(scratch_, channel, entries);
  }
  index.message_index_length = scratch_.size();
  Emit(scratch_);
  Flush();

  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_entries_.clear();
}

void McapWriter::AddMetadata(const Metadata& metadata) {
  if (closed_) throw std::logic_error("McapWriter::AddMetadata after Close");
  Bytes record;
  detail::EncodeMetadata(record, metadata);
  metadata_indexes_.push_back(MetadataIndex{position_, record.size(), metadata.name});
  Emit(record);
  Flush();
  ++stats_.metadata_count;
}

void McapWriter::Close() {
  if (closed_) return;
  FlushChunk();
  Bytes data_end;
  detail::EncodeDataEnd(data_end, data_crc_);
  Emit(data_end, false);
  WriteSummary();
  closed_ = true;
  errno = 0;
  if (std::fclose(out_.release()) != 0) Fail("close failed");
}

void McapWriter::WriteSummary() {
  const std::uint64_t summary_start = position_;
  Bytes summary;
  std::vector<SummaryOffset> offsets;
  // Groups in a fixed order, each one opcode (the spec asks summary records grouped).
  auto group = [&](Opcode op, auto encode_all) {
    const std::size_t before = summary.size();
    encode_all();
    if (summary.size() > before) {
      offsets.push_back(SummaryOffset{op, summary_start + before, summary.size() - before});
    }
  };
  group(Opcode::kSchema, [&] { for (const auto& s : schemas_) detail::EncodeSchema(summary, s); });
  group(Opcode::kChannel, [&] { for (const auto& c : channels_) detail::EncodeChannel(summary, c); });
  group(Opcode::kStatistics, [&] { detail::EncodeStatistics(summary, stats_); });
  group(Opcode::kChunkIndex,
        [&] { for (const auto& c : chunk_indexes_) detail::EncodeChunkIndex(summary, c); });
  group(Opcode::kMetadataIndex,
        [&] { for (const auto& m : metadata_indexes_) detail::EncodeMetadataIndex(summary, m); });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& o : offsets) detail::EncodeSummaryOffset(summary, o);

  Bytes footer;
  detail::EncodeFooter(footer, Footer{summary_start, summary_offset_start, 0});
  // The CRC covers the summary and the footer up to (not including) summary_crc.
  std::uint32_t crc = detail::Crc32(0, summary.data(), summary.size());
  crc = detail::Crc32(crc, footer.data(), footer.size() - 4);
  footer.resize(footer.size() - 4);
  ByteWriter(footer).U32(crc);
  footer.insert(footer.end(), kMagic.begin(), kMagic.end());
  Emit(summary, false);
  Emit(footer, false);
  Flush();
}

}  // namespace overwatch::bag
