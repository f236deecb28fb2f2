#pragma once
// MCAP records as plain values, as the public MCAP specification (major version 0) defines
// them. Integers are little-endian on disk; times are nanoseconds since an epoch the writer
// chooses (overwatch: the Unix epoch). Nothing here knows about DDS or ROS 2.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace overwatch::bag {

using Timestamp = std::uint64_t;  // ns
using ChannelId = std::uint16_t;
using SchemaId = std::uint16_t;   // 0 means "no schema"
using Bytes = std::vector<std::uint8_t>;
using StringMap = std::map<std::string, std::string>;

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': the first and last 8 bytes of every MCAP file.
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
std::string_view to_string(Opcode op);  // "Chunk", ...; "Unknown" for others

// Chunk compression. On disk: "", "zstd", "lz4" (LZ4 frame format).
enum class Compression : std::uint8_t { kNone, kZstd, kLz4 };
std::string_view to_string(Compression c);       // "none", "zstd", "lz4" (for people)
std::string_view WireName(Compression c);        // "", "zstd", "lz4" (in the file)
// The compression a chunk names; empty for a name this reader cannot decompress.
std::optional<Compression> CompressionFromWire(std::string_view name);

// Any malformed, truncated, inconsistent or unsupported MCAP input. what() is one line and
// names the byte offset in the file where the problem was found.
class McapError : public std::runtime_error {
 public:
  McapError(std::uint64_t offset, const std::string& problem);
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

struct Header {
  std::string profile;  // "ros2" for ROS 2 bags
  std::string library;
};

struct Footer {
  std::uint64_t summary_start = 0;         // 0: no summary section
  std::uint64_t summary_offset_start = 0;  // 0: no summary offset section
  std::uint32_t summary_crc = 0;           // 0: not available
};

struct Schema {
  SchemaId id = 0;
  std::string name;      // ROS 2: "pkg/msg/Type"
  std::string encoding;  // ROS 2: "ros2msg"
  Bytes data;            // ROS 2: the .msg text with its dependencies
};

struct Channel {
  ChannelId id = 0;
  SchemaId schema_id = 0;
  std::string topic;             // ROS 2: "/r4/cmd_vel"
  std::string message_encoding;  // ROS 2: "cdr"
  StringMap metadata;            // ROS 2: "offered_qos_profiles"
};

struct Message {
  ChannelId channel_id = 0;
  std::uint32_t sequence = 0;
  Timestamp log_time = 0;
  Timestamp publish_time = 0;
  Bytes data;  // ROS 2: CDR with its 4-byte encapsulation header, as on the wire
};

struct ChunkIndex {
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;  // of the Chunk record (its opcode) in the file
  std::uint64_t chunk_length = 0;        // of the whole Chunk record
  std::map<ChannelId, std::uint64_t> message_index_offsets;  // file offsets
  std::uint64_t message_index_length = 0;
  std::string compression;  // as on disk
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::map<ChannelId, std::uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;  // rosbag2 writes "rosbag2" with key "ROS_DISTRO"
  StringMap metadata;
};

struct MetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  Opcode group_opcode = Opcode::kSchema;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

}  // namespace overwatch::bag
