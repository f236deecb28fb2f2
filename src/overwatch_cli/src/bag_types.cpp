#include "bag_types.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>

#include "overwatch/msgs/ros2msg.hpp"
#include "overwatch/msgs/topic_types.hpp"

namespace overwatch::cli {

namespace {

using Rq = bag::RecordedQos;

struct Ros2Type {
  std::string_view name;
  std::string_view definition;
  std::string_view type_hash;
};

#define OVERWATCH_CLI_ROS2MSG_ENTRY(T)                                                          \
  Ros2Type{::overwatch::msgs::Ros2Msg<T>::kName, ::overwatch::msgs::Ros2Msg<T>::kDefinition, \
           ::overwatch::msgs::Ros2Msg<T>::kTypeHash},
constexpr std::array kTypes{OVERWATCH_MSGS_FOR_EACH_STRUCT(OVERWATCH_CLI_ROS2MSG_ENTRY)};
#undef OVERWATCH_CLI_ROS2MSG_ENTRY

std::uint64_t Ns(dds::Duration d) { return static_cast<std::uint64_t>(d.count()); }

// The smallest of the set values, or empty if any is empty (infinite wins: an offer of a
// deadline a reader does not ask for is a promise the player may not keep at another rate).
std::optional<dds::Duration> Shortest(const std::vector<Rq>& qos,
                                      std::optional<std::uint64_t> Rq::*field) {
  std::optional<dds::Duration> out;
  for (const Rq& q : qos) {
    if (!(q.*field)) return std::nullopt;
    const dds::Duration d(static_cast<std::int64_t>(*(q.*field)));
    if (!out || d < *out) out = d;
  }
  return out;
}

}  // namespace

std::optional<std::string_view> Ros2Definition(std::string_view ros_type) {
  for (const Ros2Type& t : kTypes) {
    if (t.name == ros_type) return t.definition;
  }
  return std::nullopt;
}

std::optional<std::string_view> Ros2TypeHash(std::string_view ros_type) {
  for (const Ros2Type& t : kTypes) {
    if (t.name == ros_type) return t.type_hash;
  }
  return std::nullopt;
}

bag::RecordedQos ToRecordedQos(const dds::EndpointQos& offered) {
  Rq q;
  if (offered.history) {
    q.history = *offered.history == dds::History::kKeepAll ? Rq::History::kKeepAll : Rq::History::kKeepLast;
  } else {
    q.history = Rq::History::kUnknown;
  }
  q.depth = offered.depth ? static_cast<std::uint32_t>(std::max(0, *offered.depth)) : 0;
  q.reliability = offered.reliability == dds::Reliability::kReliable ? Rq::Reliability::kReliable
                                                                     : Rq::Reliability::kBestEffort;
  q.durability = offered.durability == dds::DurabilityKind::kVolatile ? Rq::Durability::kVolatile
                                                                      : Rq::Durability::kTransientLocal;
  if (offered.deadline) q.deadline_ns = Ns(*offered.deadline);
  switch (offered.liveliness) {
    case dds::LivelinessKind::kAutomatic: q.liveliness = Rq::Liveliness::kAutomatic; break;
    case dds::LivelinessKind::kManualByTopic: q.liveliness = Rq::Liveliness::kManualByTopic; break;
    case dds::LivelinessKind::kManualByParticipant: q.liveliness = Rq::Liveliness::kUnknown; break;
  }
  if (offered.liveliness_lease) q.liveliness_lease_ns = Ns(*offered.liveliness_lease);
  return q;
}

dds::QosProfile RecorderQos(const std::vector<dds::EndpointQos>& offered) {
  const bool reliable = !offered.empty() && std::all_of(offered.begin(), offered.end(), [](const auto& o) {
    return o.reliability == dds::Reliability::kReliable;
  });
  const bool latched = !offered.empty() && std::all_of(offered.begin(), offered.end(), [](const auto& o) {
    return o.durability != dds::DurabilityKind::kVolatile;
  });
  dds::QosProfile q = dds::QosProfile::Ros2Default();
  q.name = "bag_record";
  return q.WithReliability(reliable ? dds::Reliability::kReliable : dds::Reliability::kBestEffort)
      .WithDurability(latched ? dds::Durability::kTransientLocal : dds::Durability::kVolatile)
      .WithHistory(dds::History::kKeepLast, 1000);
}

dds::QosProfile PlaybackQos(const std::vector<bag::RecordedQos>& recorded, bool large) {
  dds::QosProfile q = dds::QosProfile::Ros2Default();
  q.name = "bag_play";
  q.sample_size = large ? dds::SampleSize::kLarge : dds::SampleSize::kSmall;
  if (recorded.empty()) return q;
  const auto all = [&](auto pred) { return std::all_of(recorded.begin(), recorded.end(), pred); };
  q.reliability = all([](const Rq& r) { return r.reliability == Rq::Reliability::kReliable; })
                      ? dds::Reliability::kReliable
                      : dds::Reliability::kBestEffort;
  q.durability = all([](const Rq& r) { return r.durability == Rq::Durability::kTransientLocal; })
                     ? dds::Durability::kTransientLocal
                     : dds::Durability::kVolatile;
  std::uint32_t depth = 0;
  for (const Rq& r : recorded) depth = std::max(depth, r.depth);
  q.depth = depth == 0 ? 10 : static_cast<std::int32_t>(std::min<std::uint32_t>(depth, 10000));
  q.deadline = Shortest(recorded, &Rq::deadline_ns);
  q.liveliness_lease = Shortest(recorded, &Rq::liveliness_lease_ns);
  q.liveliness = all([](const Rq& r) { return r.liveliness == Rq::Liveliness::kManualByTopic; })
                     ? dds::LivelinessKind::kManualByTopic
                     : dds::LivelinessKind::kAutomatic;
  return q;
}

bool StartsWithHeader(std::string_view definition) {
  std::size_t at = 0;
  while (at < definition.size()) {
    const std::size_t end = std::min(definition.find('\n', at), definition.size());
    const std::string_view line = definition.substr(at, end - at);
    at = end + 1;
    if (line.empty() || line[0] == '#' || line.find('=') != std::string_view::npos) continue;
    return line == "std_msgs/Header header";
  }
  return false;
}

std::optional<std::int64_t> HeaderStampNs(const std::uint8_t* data, std::size_t size) {
  if (size < 12 || data[0] != 0 || data[1] > 1) return std::nullopt;
  std::uint8_t sec_bytes[4];
  std::uint8_t nsec_bytes[4];
  std::memcpy(sec_bytes, data + 4, 4);
  std::memcpy(nsec_bytes, data + 8, 4);
  const bool little = data[1] == 1;
  auto u32 = [little](const std::uint8_t* b) {
    return little ? (std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
                     std::uint32_t{b[3]} << 24)
                  : (std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 |
                     std::uint32_t{b[0]} << 24);
  };
  const auto sec = static_cast<std::int32_t>(u32(sec_bytes));
  const std::uint32_t nsec = u32(nsec_bytes);
  if (nsec >= 1'000'000'000u) return std::nullopt;
  return std::int64_t{sec} * 1'000'000'000 + nsec;
}

}  // namespace overwatch::cli
