#pragma once
// The QoS an endpoint announces in discovery (what DDS's built-in publication and subscription
// topics carry), wider than QosProfile: other tools' endpoints may use any DDS value. And the
// DDS request/offered check between a writer's offer and a reader's request: a pure function.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {

// Ordered as DDS orders them for request/offered (LivelinessKind: qos.hpp).
enum class DurabilityKind : std::uint8_t { kVolatile, kTransientLocal, kTransient, kPersistent };
enum class OwnershipKind : std::uint8_t { kShared, kExclusive };

std::string_view to_string(DurabilityKind d);
std::string_view to_string(OwnershipKind o);

struct EndpointQos {
  Reliability reliability = Reliability::kBestEffort;  // DDS defaults for readers
  DurabilityKind durability = DurabilityKind::kVolatile;
  std::optional<History> history;  // when the vendor announces it (not part of DDS discovery)
  std::optional<std::int32_t> depth;
  std::optional<Duration> deadline;  // empty: infinite
  LivelinessKind liveliness = LivelinessKind::kAutomatic;
  std::optional<Duration> liveliness_lease;  // empty: infinite
  OwnershipKind ownership = OwnershipKind::kShared;
  std::int32_t ownership_strength = 0;   // writers
  std::vector<std::string> partitions;   // empty: the default partition ""

  // What an overwatch entity with this profile announces.
  static EndpointQos From(const QosProfile& profile);
};

struct QosIncompatibility {
  QosPolicy policy;
  std::string reason;  // "reader requests reliable, writer offers best effort"
};

// DDS's request/offered rules, writer `offered` against reader `requested`: reliability (offer
// at least as reliable), durability (offer at least as durable), deadline (offered period at most
// the requested one), liveliness (offered kind at least the requested kind, offered lease at most
// the requested one), ownership (same kind); and partitions (at least one in common; '*' and '?'
// match as in DDS). Empty: the two match. One entry per failing policy, in that order.
std::vector<QosIncompatibility> CheckCompatibility(const EndpointQos& offered,
                                                   const EndpointQos& requested);

// "reliable, transient_local, keep_last 10, deadline 500 ms, automatic lease 1 s, shared"
std::string Describe(const EndpointQos& qos);

}  // namespace overwatch::dds
