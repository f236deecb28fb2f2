#pragma once
// An MCAP reader. Open() reads the footer and the summary when the file has them (indexed:
// schemas, channels, statistics, chunk indexes come from the summary, with its CRC checked);
// otherwise, or when the summary holds no chunk index for the file's messages, it scans the
// data section once, record by record, and rebuilds them. A file that ends inside a record (a
// killed recorder) is read up to its last complete record: truncation() says where it stopped.
//
// Every malformed, inconsistent or lying input (bad magic, bad CRC, a length or an offset past
// the end, an unknown channel, an unsupported compression...) throws one McapError; the reader
// never reads outside its source. Memory: the summary, and during Messages() the decoded
// messages of the chunks that overlap in time (one chunk for a recording in time order).
// A const McapReader may be shared by threads; each MessageCursor belongs to one thread.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "overwatch/bag/byte_source.hpp"
#include "overwatch/bag/mcap_types.hpp"

namespace overwatch::bag {

// Where a linear scan stopped before the end of the file.
struct Truncation {
  std::uint64_t offset = 0;         // of the first byte not read (start of the partial record)
  std::uint64_t dropped_bytes = 0;  // from there to the end of the file
  std::string reason;               // e.g. "truncated Chunk record: length 1048689, 5123 bytes left"
};

// A run of data-section records read as one piece: a chunk, or a stretch of messages written
// outside chunks.
struct DataBlock {
  bool is_chunk = true;
  std::uint64_t offset = 0;  // of the first record
  std::uint64_t length = 0;  // bytes of records (for a chunk: the whole Chunk record)
  Timestamp start_time = 0;
  Timestamp end_time = 0;
  std::set<ChannelId> channels;  // empty: unknown (read the block to know)
  std::string compression;       // chunks: as on disk
  std::uint64_t uncompressed_size = 0;
};

struct ReadOptions {
  std::optional<std::set<ChannelId>> channels;  // empty optional: all channels
  Timestamp start_time = 0;                               // inclusive
  Timestamp end_time = std::numeric_limits<Timestamp>::max();  // inclusive
};

struct MessageView {
  const Channel* channel = nullptr;  // never null; owned by the reader
  const Schema* schema = nullptr;    // null when the channel has no schema
  Message message;
};

class McapReader;
struct McapReaderBuffers {
  Bytes file;   // the block as read from the source
  Bytes chunk;  // the decompressed chunk
};

// Messages in log-time order (ties: file order). Pull with Next(); the reader must outlive it.
class MessageCursor {
 public:
  MessageCursor(const McapReader& reader, ReadOptions options);
  // The next message, or empty at the end. Throws McapError.
  std::optional<MessageView> Next();

 private:
  struct Pending {
    Timestamp log_time;
    // Ties in file order: the block's offset, then the place in its block (not the load order:
    // blocks load by start time, so a later block may load first; found by fuzzing).
    std::uint64_t block_offset;
    std::uint64_t index;
    Message message;
    bool operator>(const Pending& o) const {
      if (log_time != o.log_time) return log_time > o.log_time;
      return block_offset != o.block_offset ? block_offset > o.block_offset : index > o.index;
    }
  };
  bool Wanted(const DataBlock& block) const;
  void Load(const DataBlock& block);

  const McapReader& reader_;
  ReadOptions options_;
  std::vector<const DataBlock*> blocks_;  // by start time
  std::size_t next_block_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> heap_;
  McapReaderBuffers buffers_;
};

class McapReader {
 public:
  // Throws BagIoError (cannot open) or McapError.
  static McapReader Open(const std::filesystem::path& file);
  // The same from bytes in memory (no file): the entry point for fuzzing.
  static McapReader ParseFrom(Bytes bytes);
  explicit McapReader(std::unique_ptr<ByteSource> source);

  const Header& header() const { return header_; }
  const std::map<SchemaId, Schema>& schemas() const { return schemas_; }
  const std::map<ChannelId, Channel>& channels() const { return channels_; }
  // From the summary, or counted by the scan.
  const Statistics& statistics() const { return stats_; }
  const std::vector<DataBlock>& blocks() const { return blocks_; }
  // True when the summary was read (and its CRC, when present, matched).
  bool indexed() const { return indexed_; }
  const std::optional<Truncation>& truncation() const { return truncation_; }
  std::uint64_t file_size() const { return source_->size(); }

  // Every Metadata record (through the metadata indexes, or found by the scan).
  std::vector<Metadata> ReadMetadata() const;
  MessageCursor Messages(ReadOptions options = {}) const { return MessageCursor(*this, std::move(options)); }

  // Reads the chunk or block and returns its messages in file order (CRC checked). For the
  // cursor, and for tools that walk blocks themselves. The buffers are scratch space, reused
  // between calls (large fresh allocations cost page faults).
  std::vector<Message> ReadBlock(const DataBlock& block, McapReaderBuffers& buffers) const;
  const Channel& ChannelOf(const Message& m, std::uint64_t offset) const;

 private:
  void ReadHeader();
  bool ReadSummary();  // false: no usable footer/summary
  void Scan();         // rebuilds everything from the data section
  void AddSchema(const Schema& s, std::uint64_t offset);
  void AddChannel(const Channel& c, std::uint64_t offset);

  std::unique_ptr<ByteSource> source_;
  std::uint64_t data_start_ = 0;  // first byte after the header record
  Header header_;
  std::map<SchemaId, Schema> schemas_;
  std::map<ChannelId, Channel> channels_;
  Statistics stats_;
  std::vector<DataBlock> blocks_;
  std::vector<MetadataIndex> metadata_indexes_;
  bool indexed_ = false;
  std::optional<Truncation> truncation_;
};

}  // namespace overwatch::bag
