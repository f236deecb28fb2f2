#include "overwatch/bag/bag_info.hpp"

#include <algorithm>
#include <ctime>
#include <iomanip>
#include <sstream>

#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::bag {

namespace {

constexpr Timestamp kNsPerSec = 1'000'000'000ull;

std::string Seconds(Timestamp ns) {
  std::ostringstream out;
  out << ns / kNsPerSec << '.' << std::setw(9) << std::setfill('0') << ns % kNsPerSec;
  return out.str();
}

std::string IndexLine(const BagInfo& info) {
  if (info.indexed) return "summary (indexed: seekable)";
  std::string s = "none: rebuilt by a linear scan";
  if (info.truncation) {
    s += "; file cut at byte " + std::to_string(info.truncation->offset) + " (" +
         std::to_string(info.truncation->dropped_bytes) + " bytes dropped: " +
         info.truncation->reason + ")";
  }
  return s;
}

}  // namespace

BagInfo DescribeBag(const McapReader& reader, std::string file) {
  BagInfo info;
  info.file = std::move(file);
  info.size_bytes = reader.file_size();
  info.profile = reader.header().profile;
  info.library = reader.header().library;
  const Statistics& stats = reader.statistics();
  info.message_count = stats.message_count;
  info.start_time = stats.message_start_time;
  info.end_time = stats.message_end_time;
  info.chunk_count = stats.chunk_count;
  for (const auto& block : reader.blocks()) {
    if (!block.is_chunk) continue;
    const auto c = CompressionFromWire(block.compression);
    info.compressions.insert(c ? std::string(to_string(*c)) : block.compression);
  }
  for (const auto& [id, channel] : reader.channels()) {
    TopicInfo t;
    t.topic = channel.topic;
    t.message_encoding = channel.message_encoding;
    if (const auto s = reader.schemas().find(channel.schema_id); s != reader.schemas().end()) {
      t.type = s->second.name;
      t.schema_encoding = s->second.encoding;
    }
    if (const auto c = stats.channel_message_counts.find(id); c != stats.channel_message_counts.end()) {
      t.message_count = c->second;
    }
    t.offered_qos_profiles = OfferedQosYamlOf(reader, channel);  // late writers' too
    info.topics.push_back(std::move(t));
  }
  std::sort(info.topics.begin(), info.topics.end(),
            [](const TopicInfo& a, const TopicInfo& b) { return a.topic < b.topic; });
  for (const auto& m : reader.ReadMetadata()) {
    if (m.name != kRosbag2MetadataName) continue;
    if (const auto d = m.metadata.find(kRosDistroKey); d != m.metadata.end()) info.ros_distro = d->second;
  }
  info.indexed = reader.indexed();
  info.truncation = reader.truncation();
  return info;
}

BagInfo DescribeBagFile(const std::filesystem::path& file) {
  const McapReader reader = McapReader::Open(file);
  return DescribeBag(reader, file.filename().string());
}

std::string FormatTimestamp(Timestamp ns) {
  const std::time_t secs = static_cast<std::time_t>(ns / kNsPerSec);
  std::tm utc{};
  gmtime_r(&secs, &utc);
  std::ostringstream out;
  out << std::put_time(&utc, "%Y-%m-%d %H:%M:%S") << '.' << std::setw(9) << std::setfill('0')
      << ns % kNsPerSec << " UTC (" << Seconds(ns) << ')';
  return out.str();
}

std::string FormatSize(std::uint64_t bytes) {
  static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(bytes);
  int unit = 0;
  while (v >= 1024.0 && unit < 4) {
    v /= 1024.0;
    ++unit;
  }
  std::ostringstream out;
  if (unit == 0) {
    out << bytes << " B";
  } else {
    out << std::fixed << std::setprecision(1) << v << ' ' << kUnits[unit];
  }
  return out.str();
}

std::string FormatBagInfo(const BagInfo& info) {
  std::ostringstream out;
  auto line = [&](const char* key, const std::string& value) {
    out << std::left << std::setw(19) << key << value << '\n';
  };
  line("Files:", info.file);
  line("Bag size:", FormatSize(info.size_bytes));
  line("Storage id:", "mcap (profile \"" + info.profile + "\", library \"" + info.library + "\")");
  if (!info.ros_distro.empty()) line("ROS Distro:", info.ros_distro);
  line("Duration:", Seconds(info.duration_ns()) + "s");
  line("Start:", FormatTimestamp(info.start_time));
  line("End:", FormatTimestamp(info.end_time));
  line("Messages:", std::to_string(info.message_count));
  std::string compressions;
  for (const auto& c : info.compressions) compressions += (compressions.empty() ? "" : ", ") + c;
  line("Chunks:", std::to_string(info.chunk_count) +
                      (compressions.empty() ? "" : " (compression: " + compressions + ")"));
  line("Index:", IndexLine(info));
  bool first = true;
  for (const auto& t : info.topics) {
    line(first ? "Topic information:" : "",
         "Topic: " + t.topic + " | Type: " + t.type + " | Count: " + std::to_string(t.message_count) +
             " | Serialization Format: " + t.message_encoding);
    first = false;
  }
  if (first) line("Topic information:", "");
  return out.str();
}

}  // namespace overwatch::bag
