#include "compression.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

namespace overwatch::bag::detail {

namespace {

constexpr std::size_t kStep = 1 << 16;                // decompression output step
constexpr std::uint64_t kInitialReserve = 16u << 20;  // at most this much before data proves it

[[noreturn]] void Corrupt(std::uint64_t offset, Compression c, const std::string& why) {
  throw McapError(offset, std::string(to_string(c)) + " chunk: " + why);
}

// Appends produced bytes, refusing to exceed expected_size.
void Append(Bytes& out, const std::uint8_t* data, std::size_t n, std::uint64_t expected_size,
            std::uint64_t offset, Compression c) {
  if (out.size() + n > expected_size) {
    Corrupt(offset, c, "decompresses to more than its uncompressed_size " +
                           std::to_string(expected_size));
  }
  out.insert(out.end(), data, data + n);
}

void DecompressZstd(const std::uint8_t* data, std::size_t size, std::uint64_t expected_size,
                    std::uint64_t offset, Bytes& out) {
  std::unique_ptr<ZSTD_DStream, decltype(&ZSTD_freeDStream)> stream(ZSTD_createDStream(),
                                                                    &ZSTD_freeDStream);
  ZSTD_initDStream(stream.get());
  ZSTD_inBuffer in{data, size, 0};
  std::uint8_t step[kStep];
  std::size_t last = 1;
  while (in.pos < in.size || last != 0) {
    ZSTD_outBuffer o{step, sizeof(step), 0};
    last = ZSTD_decompressStream(stream.get(), &o, &in);
    if (ZSTD_isError(last)) Corrupt(offset, Compression::kZstd, ZSTD_getErrorName(last));
    Append(out, step, o.pos, expected_size, offset, Compression::kZstd);
    if (o.pos == 0 && in.pos == in.size && last != 0) {
      Corrupt(offset, Compression::kZstd, "stream ends inside a frame");
    }
  }
}

void DecompressLz4(const std::uint8_t* data, std::size_t size, std::uint64_t expected_size,
                   std::uint64_t offset, Bytes& out) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
    Corrupt(offset, Compression::kLz4, "no decompression context");
  }
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(
      raw, &LZ4F_freeDecompressionContext);
  std::uint8_t step[kStep];
  std::size_t pos = 0;
  std::size_t hint = 1;
  while (hint != 0) {
    std::size_t out_size = sizeof(step);
    std::size_t in_size = size - pos;
    hint = LZ4F_decompress(ctx.get(), step, &out_size, data + pos, &in_size, nullptr);
    if (LZ4F_isError(hint)) Corrupt(offset, Compression::kLz4, LZ4F_getErrorName(hint));
    pos += in_size;
    Append(out, step, out_size, expected_size, offset, Compression::kLz4);
    if (hint != 0 && pos == size && out_size == 0) {
      Corrupt(offset, Compression::kLz4, "stream ends inside a frame");
    }
  }
  if (pos != size) Corrupt(offset, Compression::kLz4, "bytes after the end of the frame");
}

}  // namespace

std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {  // zlib takes a uInt length
    const auto n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = static_cast<std::uint32_t>(crc32(crc, data, n));
    data += n;
    size -= n;
  }
  return crc;
}

void Compress(Compression c, int zstd_level, const std::uint8_t* data, std::size_t size, Bytes& out) {
  switch (c) {
    case Compression::kNone:
      out.assign(data, data + size);
      return;
    case Compression::kZstd: {
      out.resize(ZSTD_compressBound(size));
      const std::size_t n = ZSTD_compress(out.data(), out.size(), data, size, zstd_level);
      if (ZSTD_isError(n)) throw McapError(0, std::string("zstd: ") + ZSTD_getErrorName(n));
      out.resize(n);
      return;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = size;
      out.resize(LZ4F_compressFrameBound(size, &prefs));
      const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), data, size, &prefs);
      if (LZ4F_isError(n)) throw McapError(0, std::string("lz4: ") + LZ4F_getErrorName(n));
      out.resize(n);
      return;
    }
  }
}

void Decompress(Compression c, const std::uint8_t* data, std::size_t size,
                std::uint64_t expected_size, std::uint64_t offset, Bytes& out) {
  out.clear();
  out.reserve(static_cast<std::size_t>(std::min(expected_size, kInitialReserve)));
  switch (c) {
    case Compression::kNone:
      if (size != expected_size) {
        Corrupt(offset, c, "records are " + std::to_string(size) + " bytes, uncompressed_size " +
                               std::to_string(expected_size));
      }
      out.assign(data, data + size);
      return;
    case Compression::kZstd: DecompressZstd(data, size, expected_size, offset, out); break;
    case Compression::kLz4: DecompressLz4(data, size, expected_size, offset, out); break;
  }
  if (out.size() != expected_size) {
    Corrupt(offset, c, "decompresses to " + std::to_string(out.size()) +
                           " bytes, uncompressed_size says " + std::to_string(expected_size));
  }
}

}  // namespace overwatch::bag::detail
