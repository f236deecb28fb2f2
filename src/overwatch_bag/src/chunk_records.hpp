#pragma once
// The records inside one Chunk: decompressed, CRC-checked, walked one by one.
#include <cstdint>
#include <functional>

#include "records.hpp"

namespace overwatch::bag::detail {

// content: the Chunk record's content at file offset content_offset. Decompresses into
// scratch, checks uncompressed_crc (when non-zero), then calls visit for each inner record
// (Schema, Channel, Message; any other known record inside a chunk throws McapError; unknown
// opcodes are skipped).
void ForEachChunkRecord(const std::uint8_t* content, std::uint64_t size,
                        std::uint64_t content_offset, Bytes& scratch,
                        const std::function<void(const RecordView&)>& visit);

}  // namespace overwatch::bag::detail
