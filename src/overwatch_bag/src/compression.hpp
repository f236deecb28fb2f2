#pragma once
// Chunk compression (zstd frames, LZ4 frames) and CRC-32 (zlib's, the one MCAP uses).
#include <cstddef>
#include <cstdint>

#include "overwatch/bag/mcap_types.hpp"

namespace overwatch::bag::detail {

// CRC-32 (ISO-HDLC, as zlib's crc32) of data, continuing from crc (0 to start).
std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

// Replaces out with the compressed form of [data, data + size). kNone copies.
void Compress(Compression c, int zstd_level, const std::uint8_t* data, std::size_t size, Bytes& out);

// Replaces out with exactly expected_size decompressed bytes. The output grows with what the
// stream really yields (a lying expected_size costs no allocation); a stream that yields more
// or fewer bytes than expected_size, or is corrupt, throws McapError at offset.
void Decompress(Compression c, const std::uint8_t* data, std::size_t size,
                std::uint64_t expected_size, std::uint64_t offset, Bytes& out);

}  // namespace overwatch::bag::detail
