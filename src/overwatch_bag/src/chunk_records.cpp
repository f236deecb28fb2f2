#include "chunk_records.hpp"

#include <string>

#include "compression.hpp"

namespace overwatch::bag::detail {

void ForEachChunkRecord(const std::uint8_t* content, std::uint64_t size,
                        std::uint64_t content_offset, Bytes& scratch,
                        const std::function<void(const RecordView&)>& visit) {
  const ChunkRecord chunk =
      ParseChunk(ByteReader(content, static_cast<std::size_t>(size), content_offset));
  const auto compression = CompressionFromWire(chunk.compression);
  if (!compression) {
    throw McapError(content_offset, "unsupported chunk compression \"" + chunk.compression +
                                        "\" (this reader knows \"\", zstd, lz4)");
  }
  Decompress(*compression, chunk.records, static_cast<std::size_t>(chunk.records_size),
             chunk.uncompressed_size, chunk.records_offset, scratch);
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t crc = Crc32(0, scratch.data(), scratch.size());
    if (crc != chunk.uncompressed_crc) {
      throw McapError(content_offset, "chunk CRC " + std::to_string(crc) + ", the chunk says " +
                                          std::to_string(chunk.uncompressed_crc));
    }
  }
  // Offsets inside the chunk are reported as records_offset + uncompressed offset.
  ByteReader inner(scratch.data(), scratch.size(), chunk.records_offset);
  RecordView record;
  while (NextRecord(inner, &record)) {
    switch (static_cast<Opcode>(record.opcode)) {
      case Opcode::kSchema:
      case Opcode::kChannel:
      case Opcode::kMessage: visit(record); break;
      case Opcode::kHeader:
      case Opcode::kFooter:
      case Opcode::kChunk:
      case Opcode::kMessageIndex:
      case Opcode::kChunkIndex:
      case Opcode::kAttachment:
      case Opcode::kAttachmentIndex:
      case Opcode::kStatistics:
      case Opcode::kMetadata:
      case Opcode::kMetadataIndex:
      case Opcode::kSummaryOffset:
      case Opcode::kDataEnd:
        throw McapError(record.offset, std::string(to_string(static_cast<Opcode>(record.opcode))) +
                                           " record inside a chunk");
      default: break;  // unknown opcodes: skipped, as the spec asks
    }
  }
}

}  // namespace overwatch::bag::detail
