#pragma once
// Shared by the bag tests: a temporary directory, a sample ROS 2 bag with known content, and
// reading every message back.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/bag/mcap_writer.hpp"
#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::bag::test {

// A fresh directory under the system temp dir, removed (with its files) on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct SampleTopic {
  std::string topic;
  std::string type;
  std::string definition;
  std::vector<RecordedQos> qos;
  std::string type_hash;  // the channel's topic_type_hash ("" when none)
};

struct WrittenMessage {
  std::string topic;
  Timestamp log_time = 0;
  Timestamp publish_time = 0;
  std::uint32_t sequence = 0;
  Bytes data;
};

inline bool operator==(const WrittenMessage& a, const WrittenMessage& b) {
  return a.topic == b.topic && a.log_time == b.log_time && a.publish_time == b.publish_time &&
         a.sequence == b.sequence && a.data == b.data;
}

// Three topics (two share a type), count messages of 4..~3000 bytes with log times that go
// back now and then (so chunks overlap in time), written by Ros2BagWriter and closed.
struct SampleBag {
  std::vector<SampleTopic> topics;
  std::vector<WrittenMessage> messages;  // in write order
};
SampleBag SampleTopics();
SampleBag WriteSampleBag(const std::filesystem::path& file, const McapWriterOptions& options,
                         int count, bool close = true);

// messages sorted by log time, ties in write order: what a reader must yield.
std::vector<WrittenMessage> InLogTimeOrder(std::vector<WrittenMessage> messages);

// Every message of the reader (log-time order) as topic + fields.
std::vector<WrittenMessage> ReadAll(const McapReader& reader, ReadOptions options = {});

Bytes ReadFileBytes(const std::filesystem::path& file);
void WriteFileBytes(const std::filesystem::path& file, const Bytes& bytes);

// What a WrittenMessage's data holds for ExpectedJson: the message's bytes, or their SHA-256
// (32 bytes; for bags too big to hold, e.g. a recorded mission's camera frames).
enum class MessageData : std::uint8_t { kBytes, kSha256 };

// The expected.json the interop validator reads.
std::string ExpectedJson(const SampleBag& bag, const std::string& compression,
                         const std::string& ros_distro, MessageData data = MessageData::kBytes);

}  // namespace overwatch::bag::test
