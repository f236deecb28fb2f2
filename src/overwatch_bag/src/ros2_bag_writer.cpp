#include <stdexcept>
#include <string>

#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::bag {

namespace {

McapWriterOptions WithRos2Profile(McapWriterOptions options) {
  options.profile = kRos2Profile;
  return options;
}

}  // namespace

Ros2BagWriter::Ros2BagWriter(const std::filesystem::path& file, McapWriterOptions options,
                             std::string ros_distro)
    : writer_(file, WithRos2Profile(std::move(options))), ros_distro_(std::move(ros_distro)) {
  // rosbag2 writes it when it closes; first here, so that a killed recorder's file has it too.
  writer_.AddMetadata(Metadata{kRosbag2MetadataName, {{kRosDistroKey, ros_distro_}}});
}

ChannelId Ros2BagWriter::AddTopic(const std::string& ros_topic, const std::string& ros_type,
                                  const std::string& msg_definition,
                                  const std::vector<RecordedQos>& offered,
                                  const std::string& type_hash) {
  if (topics_.count(ros_topic) > 0) {
    throw std::invalid_argument("topic " + ros_topic + " added twice to " + writer_.file().string());
  }
  auto schema = schemas_.find(ros_type);
  if (schema == schemas_.end()) {
    const Bytes text(msg_definition.begin(), msg_definition.end());
    schema = schemas_.emplace(ros_type, writer_.AddSchema(ros_type, kRos2SchemaEncoding, text)).first;
  }
  const StringMap metadata{{kOfferedQosKey, OfferedQosProfilesYaml(offered)},
                           {kTypeHashKey, type_hash}};
  const ChannelId id = writer_.AddChannel(ros_topic, kCdrEncoding, schema->second, metadata);
  topics_.emplace(ros_topic, id);
  sequence_[id] = 0;
  offers_[id] = Offers{ros_topic, offered, false};
  return id;
}

void Ros2BagWriter::AddOfferedQos(ChannelId channel, const RecordedQos& offered) {
  const auto it = offers_.find(channel);
  if (it == offers_.end()) {
    throw std::invalid_argument("channel " + std::to_string(channel) + " is not a topic of " +
                                writer_.file().string());
  }
  it->second.profiles.push_back(offered);
  it->second.grew = true;
}

void Ros2BagWriter::Write(ChannelId channel, Timestamp log_time, Timestamp publish_time,
                          const std::uint8_t* cdr, std::size_t size) {
  writer_.Write(channel, sequence_[channel]++, log_time, publish_time, cdr, size);
}

void Ros2BagWriter::Close() {
  if (closed_) return;
  closed_ = true;
  StringMap late;
  for (const auto& [id, o] : offers_) {
    if (o.grew) late[o.topic] = OfferedQosProfilesYaml(o.profiles);
  }
  if (!late.empty()) writer_.AddMetadata(Metadata{kOfferedQosMetadataName, late});
  writer_.Close();
}

}  // namespace overwatch::bag
