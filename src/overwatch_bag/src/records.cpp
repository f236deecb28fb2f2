#include "records.hpp"

namespace overwatch::bag::detail {

namespace {

// Appends <opcode><length placeholder>, runs body, patches the length.
template <class Body>
void Record(Bytes& out, Opcode op, Body body) {
  ByteWriter w(out);
  w.U8(static_cast<std::uint8_t>(op));
  const std::size_t at = w.BeginLength(8);
  body(w);
  w.EndLength(at, 8);
}

}  // namespace

bool NextRecord(ByteReader& reader, RecordView* record) {
  if (reader.remaining() == 0) return false;
  record->offset = reader.offset();
  if (reader.remaining() < kRecordPrefix) {
    reader.Fail("truncated record: " + std::to_string(reader.remaining()) +
                " bytes, less than an opcode and a length");
  }
  record->opcode = reader.U8("opcode");
  record->size = reader.U64("record length");
  if (record->size > reader.remaining()) {
    throw McapError(record->offset, "truncated " +
                                        std::string(to_string(static_cast<Opcode>(record->opcode))) +
                                        " record: length " + std::to_string(record->size) + ", " +
                                        std::to_string(reader.remaining()) + " bytes left");
  }
  record->content = reader.Take(record->size, "record content");
  return true;
}

void EncodeHeader(Bytes& out, const Header& h) {
  Record(out, Opcode::kHeader, [&](ByteWriter& w) {
    w.String(h.profile);
    w.String(h.library);
  });
}

void EncodeFooter(Bytes& out, const Footer& f) {
  Record(out, Opcode::kFooter, [&](ByteWriter& w) {
    w.U64(f.summary_start);
    w.U64(f.summary_offset_start);
    w.U32(f.summary_crc);
  });
}

void EncodeSchema(Bytes& out, const Schema& s) {
  Record(out, Opcode::kSchema, [&](ByteWriter& w) {
    w.U16(s.id);
    w.String(s.name);
    w.String(s.encoding);
    w.U32(static_cast<std::uint32_t>(s.data.size()));
    w.Raw(s.data.data(), s.data.size());
  });
}

void EncodeChannel(Bytes& out, const Channel& c) {
  Record(out, Opcode::kChannel, [&](ByteWriter& w) {
    w.U16(c.id);
    w.U16(c.schema_id);
    w.String(c.topic);
    w.String(c.message_encoding);
    w.StringMapField(c.metadata);
  });
}

void EncodeMessage(Bytes& out, ChannelId channel, std::uint32_t sequence, Timestamp log_time,
                   Timestamp publish_time, const std::uint8_t* data, std::size_t size) {
  Record(out, Opcode::kMessage, [&](ByteWriter& w) {
    w.U16(channel);
    w.U32(sequence);
    w.U64(log_time);
    w.U64(publish_time);
    w.Raw(data, size);
  });
}

void EncodeChunkPrefix(Bytes& out, Timestamp start, Timestamp end, std::uint64_t uncompressed_size,
                       std::uint32_t uncompressed_crc, std::string_view compression,
                       std::uint64_t records_size) {
  ByteWriter w(out);
  w.U8(static_cast<std::uint8_t>(Opcode::kChunk));
  const std::uint64_t content = 8 + 8 + 8 + 4 + 4 + compression.size() + 8 + records_size;
  w.U64(content);
  w.U64(start);
  w.U64(end);
  w.U64(uncompressed_size);
  w.U32(uncompressed_crc);
  w.String(compression);
  w.U64(records_size);
}

void EncodeMessageIndex(Bytes& out, ChannelId channel,
                        const std::vector<std::pair<Timestamp, std::uint64_t>>& entries) {
  Record(out, Opcode::kMessageIndex, [&](ByteWriter& w) {
    w.U16(channel);
    w.U32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      w.U64(time);
      w.U64(offset);
    }
  });
}

void EncodeChunkIndex(Bytes& out, const ChunkIndex& c) {
  Record(out, Opcode::kChunkIndex, [&](ByteWriter& w) {
    w.U64(c.message_start_time);
    w.U64(c.message_end_time);
    w.U64(c.chunk_start_offset);
    w.U64(c.chunk_length);
    w.U16U64MapField(c.message_index_offsets);
    w.U64(c.message_index_length);
    w.String(c.compression);
    w.U64(c.compressed_size);
    w.U64(c.uncompressed_size);
  });
}

void EncodeStatistics(Bytes& out, const Statistics& s) {
  Record(out, Opcode::kStatistics, [&](ByteWriter& w) {
    w.U64(s.message_count);
    w.U16(s.schema_count);
    w.U32(s.channel_count);
    w.U32(s.attachment_count);
    w.U32(s.metadata_count);
    w.U32(s.chunk_count);
    w.U64(s.message_start_time);
    w.U64(s.message_end_time);
    w.U16U64MapField(s.channel_message_counts);
  });
}

void EncodeMetadata(Bytes& out, const Metadata& m) {
  Record(out, Opcode::kMetadata, [&](ByteWriter& w) {
    w.String(m.name);
    w.StringMapField(m.metadata);
  });
}

void EncodeMetadataIndex(Bytes& out, const MetadataIndex& m) {
  Record(out, Opcode::kMetadataIndex, [&](ByteWriter& w) {
    w.U64(m.offset);
    w.U64(m.length);
    w.String(m.name);
  });
}

void EncodeSummaryOffset(Bytes& out, const SummaryOffset& s) {
  Record(out, Opcode::kSummaryOffset, [&](ByteWriter& w) {
    w.U8(static_cast<std::uint8_t>(s.group_opcode));
    w.U64(s.group_start);
    w.U64(s.group_length);
  });
}

void EncodeDataEnd(Bytes& out, std::uint32_t data_section_crc) {
  Record(out, Opcode::kDataEnd, [&](ByteWriter& w) { w.U32(data_section_crc); });
}

Header ParseHeader(ByteReader r) {
  Header h;
  h.profile = r.String("header profile");
  h.library = r.String("header library");
  return h;
}

Footer ParseFooter(ByteReader r) {
  Footer f;
  f.summary_start = r.U64("footer summary_start");
  f.summary_offset_start = r.U64("footer summary_offset_start");
  f.summary_crc = r.U32("footer summary_crc");
  return f;
}

Schema ParseSchema(ByteReader r) {
  Schema s;
  s.id = r.U16("schema id");
  s.name = r.String("schema name");
  s.encoding = r.String("schema encoding");
  const std::uint32_t n = r.U32("schema data");
  const std::uint8_t* data = r.Take(n, "schema data");
  s.data.assign(data, data + n);
  return s;
}

Channel ParseChannel(ByteReader r) {
  Channel c;
  c.id = r.U16("channel id");
  c.schema_id = r.U16("channel schema_id");
  c.topic = r.String("channel topic");
  c.message_encoding = r.String("channel message_encoding");
  c.metadata = r.StringMapField("channel metadata");
  return c;
}

Message ParseMessage(ByteReader r) {
  Message m;
  m.channel_id = r.U16("message channel_id");
  m.sequence = r.U32("message sequence");
  m.log_time = r.U64("message log_time");
  m.publish_time = r.U64("message publish_time");
  std::size_t size = 0;
  const std::uint8_t* data = r.Rest(&size);
  m.data.assign(data, data + size);
  return m;
}

ChunkRecord ParseChunk(ByteReader r) {
  ChunkRecord c;
  c.message_start_time = r.U64("chunk message_start_time");
  c.message_end_time = r.U64("chunk message_end_time");
  c.uncompressed_size = r.U64("chunk uncompressed_size");
  c.uncompressed_crc = r.U32("chunk uncompressed_crc");
  c.compression = r.String("chunk compression");
  c.records_size = r.U64("chunk records");
  c.records_offset = r.offset();
  c.records = r.Take(c.records_size, "chunk records");
  return c;
}

std::vector<std::pair<Timestamp, std::uint64_t>> ParseMessageIndexEntries(ByteReader r,
                                                                          ChannelId* channel) {
  *channel = r.U16("message index channel_id");
  ByteReader entries = r.Sized32("message index records");
  if (entries.remaining() % 16 != 0) entries.Fail("message index records: not a multiple of 16");
  std::vector<std::pair<Timestamp, std::uint64_t>> out;
  out.reserve(entries.remaining() / 16);
  while (entries.remaining() > 0) {
    const Timestamp t = entries.U64("message index log_time");
    out.emplace_back(t, entries.U64("message index offset"));
  }
  return out;
}

ChunkIndex ParseChunkIndex(ByteReader r) {
  ChunkIndex c;
  c.message_start_time = r.U64("chunk index message_start_time");
  c.message_end_time = r.U64("chunk index message_end_time");
  c.chunk_start_offset = r.U64("chunk index chunk_start_offset");
  c.chunk_length = r.U64("chunk index chunk_length");
  c.message_index_offsets = r.U16U64MapField("chunk index message_index_offsets");
  c.message_index_length = r.U64("chunk index message_index_length");
  c.compression = r.String("chunk index compression");
  c.compressed_size = r.U64("chunk index compressed_size");
  c.uncompressed_size = r.U64("chunk index uncompressed_size");
  return c;
}

Statistics ParseStatistics(ByteReader r) {
  Statistics s;
  s.message_count = r.U64("statistics message_count");
  s.schema_count = r.U16("statistics schema_count");
  s.channel_count = r.U32("statistics channel_count");
  s.attachment_count = r.U32("statistics attachment_count");
  s.metadata_count = r.U32("statistics metadata_count");
  s.chunk_count = r.U32("statistics chunk_count");
  s.message_start_time = r.U64("statistics message_start_time");
  s.message_end_time = r.U64("statistics message_end_time");
  s.channel_message_counts = r.U16U64MapField("statistics channel_message_counts");
  return s;
}

Metadata ParseMetadata(ByteReader r) {
  Metadata m;
  m.name = r.String("metadata name");
  m.metadata = r.StringMapField("metadata metadata");
  return m;
}

MetadataIndex ParseMetadataIndex(ByteReader r) {
  MetadataIndex m;
  m.offset = r.U64("metadata index offset");
  m.length = r.U64("metadata index length");
  m.name = r.String("metadata index name");
  return m;
}

SummaryOffset ParseSummaryOffset(ByteReader r) {
  SummaryOffset s;
  s.group_opcode = static_cast<Opcode>(r.U8("summary offset group_opcode"));
  s.group_start = r.U64("summary offset group_start");
  s.group_length = r.U64("summary offset group_length");
  return s;
}

std::uint32_t ParseDataEnd(ByteReader r) { return r.U32("data end data_section_crc"); }

}  // namespace overwatch::bag::detail
