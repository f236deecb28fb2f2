#include <string>

#include "overwatch/bag/ros2_bag.hpp"

namespace overwatch::bag {

namespace {

constexpr std::string_view kTopicPrefix = "rt";
constexpr std::string_view kDdsModule = "dds_::";

std::string Replace(std::string s, std::string_view from, std::string_view to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

}  // namespace

std::string RosTopicName(std::string_view dds_topic) {
  if (dds_topic.substr(0, kTopicPrefix.size() + 1) == "rt/") {
    return std::string(dds_topic.substr(kTopicPrefix.size()));
  }
  return std::string(dds_topic);
}

std::string DdsTopicName(std::string_view ros_topic) {
  if (!ros_topic.empty() && ros_topic.front() == '/') return std::string(kTopicPrefix) + std::string(ros_topic);
  return std::string(kTopicPrefix) + "/" + std::string(ros_topic);
}

std::string RosTypeName(std::string_view dds_type) {
  std::string name(dds_type);
  const auto module = name.rfind(kDdsModule);
  if (module != std::string::npos && !name.empty() && name.back() == '_') {
    name.erase(name.size() - 1);
    name.erase(module, kDdsModule.size());
  }
  return Replace(name, "::", "/");
}

std::string DdsTypeName(std::string_view ros_type) {
  const std::string name(ros_type);
  const auto last = name.rfind('/');
  if (last == std::string::npos) return name;
  return Replace(name.substr(0, last), "/", "::") + "::" + std::string(kDdsModule) +
         name.substr(last + 1) + "_";
}

}  // namespace overwatch::bag
