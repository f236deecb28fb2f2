// Every writer's offer of a recorded topic (Ros2BagWriter::AddOfferedQos writes them).
#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::bag {

std::string OfferedQosYamlOf(const McapReader& reader, const Channel& channel) {
  for (const Metadata& m : reader.ReadMetadata()) {
    if (m.name != kOfferedQosMetadataName) continue;
    if (const auto it = m.metadata.find(channel.topic); it != m.metadata.end()) return it->second;
  }
  const auto it = channel.metadata.find(kOfferedQosKey);
  return it == channel.metadata.end() ? std::string() : it->second;
}

}  // namespace overwatch::bag
