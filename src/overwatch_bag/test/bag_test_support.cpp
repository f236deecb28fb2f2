#include "bag_test_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <atomic>
#include <fstream>
#include <iterator>
#include <sstream>

namespace overwatch::bag::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("overwatch_bag_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

SampleBag SampleTopics() {
  RecordedQos commands;
  commands.depth = 1;
  commands.deadline_ns = 500'000'000;
  commands.liveliness_lease_ns = 1'000'000'000;
  RecordedQos sensors;
  sensors.depth = 5;
  sensors.reliability = RecordedQos::Reliability::kBestEffort;
  SampleBag bag;
  bag.topics = {
      {"/r4/cmd_vel", "geometry_msgs/msg/Twist", "Vector3 linear\nVector3 angular\n", {commands}, ""},
      {"/r4/sonar", "overwatch_msgs/msg/SonarRing", "float32[] ranges_m\n", {sensors}, ""},
      {"/r5/cmd_vel", "geometry_msgs/msg/Twist", "Vector3 linear\nVector3 angular\n", {commands, commands}, ""},
  };
  return bag;
}

SampleBag WriteSampleBag(const fs::path& file, const McapWriterOptions& options, int count,
                         bool close) {
  SampleBag bag = SampleTopics();
  Ros2BagWriter writer(file, options);
  std::vector<ChannelId> ids;
  for (const auto& t : bag.topics) ids.push_back(writer.AddTopic(t.topic, t.type, t.definition, t.qos));
  std::vector<std::uint32_t> sequence(bag.topics.size(), 0);
  for (int i = 0; i < count; ++i) {
    const std::size_t topic = static_cast<std::size_t>(i) % bag.topics.size();
    WrittenMessage m;
    m.topic = bag.topics[topic].topic;
    m.log_time = 1'797'000'000'000'000'000ull + static_cast<Timestamp>(i) * 1'000'000ull -
                 (i % 7 == 0 ? 3'000'000ull : 0ull);
    m.publish_time = m.log_time - 2000;
    m.sequence = sequence[topic]++;
    m.data.resize(4 + static_cast<std::size_t>((i * 97) % 3000));
    m.data[1] = 1;  // CDR little-endian encapsulation
    for (std::size_t b = 4; b < m.data.size(); ++b) m.data[b] = static_cast<std::uint8_t>(i * 13 + b);
    writer.Write(ids[topic], m.log_time, m.publish_time, m.data.data(), m.data.size());
    bag.messages.push_back(std::move(m));
  }
  if (close) {
    writer.Close();
  } else {
    writer.mcap().FlushChunk();
    std::raise(SIGKILL);  // only in forked children: leave the file as a killed recorder does
  }
  return bag;
}

std::vector<WrittenMessage> InLogTimeOrder(std::vector<WrittenMessage> messages) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const WrittenMessage& a, const WrittenMessage& b) { return a.log_time < b.log_time; });
  return messages;
}

std::vector<WrittenMessage> ReadAll(const McapReader& reader, ReadOptions options) {
  std::vector<WrittenMessage> out;
  auto cursor = reader.Messages(std::move(options));
  while (auto view = cursor.Next()) {
    out.push_back(WrittenMessage{view->channel->topic, view->message.log_time,
                                 view->message.publish_time, view->message.sequence,
                                 std::move(view->message.data)});
  }
  return out;
}

Bytes ReadFileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteFileBytes(const fs::path& file, const Bytes& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

namespace {

std::string Hex(const Bytes& b) {
  static const char* kDigits = "0123456789abcdef";
  std::string s;
  s.reserve(b.size() * 2);
  for (const auto c : b) {
    s += kDigits[c >> 4];
    s += kDigits[c & 15];
  }
  return s;
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string ExpectedJson(const SampleBag& bag, const std::string& compression,
                         const std::string& ros_distro, MessageData data) {
  std::ostringstream out;
  out << "{\"profile\":\"ros2\",\"compression\":" << Quoted(compression)
      << ",\"ros_distro\":" << Quoted(ros_distro) << ",\"topics\":[";
  for (std::size_t i = 0; i < bag.topics.size(); ++i) {
    const auto& t = bag.topics[i];
    out << (i ? "," : "") << "{\"topic\":" << Quoted(t.topic) << ",\"type\":" << Quoted(t.type)
        << ",\"schema_encoding\":\"ros2msg\",\"schema_text\":" << Quoted(t.definition)
        << ",\"message_encoding\":\"cdr\",\"metadata\":{\"offered_qos_profiles\":"
        << Quoted(OfferedQosProfilesYaml(t.qos)) << ",\"topic_type_hash\":" << Quoted(t.type_hash) << "}}";
  }
  out << "],\"messages\":[";
  for (std::size_t i = 0; i < bag.messages.size(); ++i) {
    const auto& m = bag.messages[i];
    out << (i ? "," : "") << "{\"topic\":" << Quoted(m.topic) << ",\"log_time\":\"" << m.log_time
        << "\",\"publish_time\":\"" << m.publish_time << "\",\"sequence\":" << m.sequence
        << (data == MessageData::kSha256 ? ",\"sha256\":\"" : ",\"data\":\"") << Hex(m.data) << "\"}";
  }
  out << "]}";
  return out.str();
}

}  // namespace overwatch::bag::test
