#pragma once
// What `overwatch bag info FILE` prints: duration, start and end, message count per topic, type,
// encoding, size, compression, whether the file is indexed; for a truncated file (a killed
// recorder) the same, from the complete chunks, and where the file was cut.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "overwatch/bag/mcap_reader.hpp"

namespace overwatch::bag {

struct TopicInfo {
  std::string topic;
  std::string type;              // schema name; empty without a schema
  std::string schema_encoding;   // "ros2msg"
  std::string message_encoding;  // "cdr"
  std::uint64_t message_count = 0;
  std::string offered_qos_profiles;  // as stored (YAML), may be empty
};

struct BagInfo {
  std::string file;
  std::uint64_t size_bytes = 0;
  std::string profile;
  std::string library;
  std::string ros_distro;  // from the "rosbag2" metadata record, if any
  std::uint64_t message_count = 0;
  Timestamp start_time = 0;  // ns since the Unix epoch; 0 when there are no messages
  Timestamp end_time = 0;
  std::uint32_t chunk_count = 0;
  std::set<std::string> compressions;  // "none", "zstd", "lz4" (of the chunks)
  std::vector<TopicInfo> topics;       // by topic name
  bool indexed = false;
  std::optional<Truncation> truncation;

  Timestamp duration_ns() const { return end_time - start_time; }
};

BagInfo DescribeBag(const McapReader& reader, std::string file);
// Throws BagIoError or McapError.
BagInfo DescribeBagFile(const std::filesystem::path& file);

// The text, in the layout of `ros2 bag info`, plus chunk, index and truncation lines.
std::string FormatBagInfo(const BagInfo& info);
// "2026-12-13 20:23:01.123456789 UTC (1797193381.123456789)"
std::string FormatTimestamp(Timestamp ns);
// "1.2 MiB", "512 B"
std::string FormatSize(std::uint64_t bytes);

}  // namespace overwatch::bag
