#pragma once
// A streaming MCAP writer: chunked (none, zstd or lz4), with a message index per channel after
// each chunk, and at Close() a summary (schemas, channels, statistics, chunk indexes, metadata
// indexes), summary offsets and the footer, so indexed readers (rosbag2, Foxglove) seek.
//
// Memory: one chunk (chunk_size uncompressed bytes plus its compressed copy) and one index
// entry per chunk and per message of the open chunk. Crash safety: every closed chunk is
// written with its message indexes and flushed to the OS before Write() returns, as are schema,
// channel and metadata records (written outside chunks). A process killed between two chunks
// leaves a file whose complete chunks McapReader recovers by a linear scan (no summary); it
// loses the messages of the open chunk, i.e. at most chunk_size bytes, or what arrived since
// the last FlushChunk(). Not thread-safe: call it from one thread (or under the caller's lock).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "overwatch/bag/mcap_types.hpp"

namespace overwatch::bag {

// Creating, writing or closing the file failed. what() names the file and the reason.
class BagIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct McapWriterOptions {
  std::string profile;                   // "ros2" for ROS 2 bags; may be empty
  std::string library = "overwatch_bag";
  Compression compression = Compression::kZstd;
  int zstd_level = 3;                    // [1, 19]
  std::size_t chunk_size = 1u << 20;     // uncompressed bytes; [1 KiB, 256 MiB]

  // Throws std::invalid_argument naming the field and the allowed range.
  void Validate() const;
};

class McapWriter {
 public:
  // Creates (truncates) file and writes the magic and the header. Throws BagIoError,
  // std::invalid_argument for bad options.
  McapWriter(const std::filesystem::path& file, McapWriterOptions options);
  // Closes the file if Close() was not called (errors are dropped: call Close() to see them).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids start at 1 and are never reused. Written to the data section at once (and flushed).
  SchemaId AddSchema(const std::string& name, const std::string& encoding, const Bytes& data);
  // schema_id 0 (no schema) or one returned by AddSchema; std::invalid_argument otherwise.
  ChannelId AddChannel(const std::string& topic, const std::string& message_encoding,
                       SchemaId schema_id, const StringMap& metadata);
  // channel from AddChannel (std::invalid_argument otherwise). Copies data into the open chunk;
  // closes the chunk when it reaches chunk_size. Throws BagIoError.
  void Write(ChannelId channel, std::uint32_t sequence, Timestamp log_time, Timestamp publish_time,
             const std::uint8_t* data, std::size_t size);
  void AddMetadata(const Metadata& metadata);
  // Closes the open chunk now (if it holds anything): bounds what a crash can lose by time.
  void FlushChunk();
  // Closes the last chunk, writes data end, summary, summary offsets, footer and magic, and
  // closes the file. Further calls do nothing. Throws BagIoError.
  void Close();

  const Statistics& statistics() const { return stats_; }
  std::uint64_t bytes_written() const { return position_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };

  void Emit(const Bytes& bytes, bool data_section = true);  // appends to the file, updates CRC
  void Flush();
  void WriteSummary();
  [[noreturn]] void Fail(const std::string& what) const;

  std::filesystem::path file_;
  McapWriterOptions options_;
  std::unique_ptr<std::FILE, FileCloser> out_;
  std::uint64_t position_ = 0;
  std::uint32_t data_crc_ = 0;
  bool closed_ = false;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics stats_;

  // The open chunk.
  Bytes chunk_;
  Bytes compressed_;
  Bytes scratch_;
  std::map<ChannelId, std::vector<std::pair<Timestamp, std::uint64_t>>> chunk_index_entries_;
  Timestamp chunk_start_ = 0;
  Timestamp chunk_end_ = 0;
};

}  // namespace overwatch::bag
