// Discovery: the store of discovered participants and endpoints, and the one vendor switch.
#include "overwatch/dds/discovery.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "overwatch/dds/detail/discovery_backend.hpp"

namespace overwatch::dds {

std::string Guid::ToString() const {
  char s[40];
  std::snprintf(s, sizeof(s), "%02x%02x%02x%02x.%02x%02x%02x%02x.%02x%02x%02x%02x.%02x%02x%02x%02x",
                bytes[0], bytes[1], bytes[2], bytes[3], bytes[4], bytes[5], bytes[6], bytes[7],
                bytes[8], bytes[9], bytes[10], bytes[11], bytes[12], bytes[13], bytes[14], bytes[15]);
  return s;
}

Guid Guid::Participant() const {
  Guid g = *this;
  g.bytes[12] = 0x00;
  g.bytes[13] = 0x00;
  g.bytes[14] = 0x01;
  g.bytes[15] = 0xc1;  // ENTITYID_PARTICIPANT
  return g;
}

bool operator==(const Guid& a, const Guid& b) { return a.bytes == b.bytes; }
bool operator<(const Guid& a, const Guid& b) { return a.bytes < b.bytes; }

std::string VendorName(std::uint16_t id) {
  switch (id) {
    case 0x0101: return "RTI Connext DDS";
    case 0x0102: return "ADLINK OpenSplice DDS";
    case 0x0103: return "OCI OpenDDS";
    case 0x0106: return "TwinOaks CoreDX DDS";
    case 0x010a: return "RTI Connext DDS Micro";
    case 0x010f: return "eProsima Fast DDS";
    case 0x0110: return "Eclipse Cyclone DDS";
    case 0x0112: return "RustDDS";
    default: break;
  }
  char s[32];
  std::snprintf(s, sizeof(s), "unknown (0x%04x)", id);
  return s;
}

std::string_view to_string(DiscoveryChange c) {
  switch (c) {
    case DiscoveryChange::kNew: return "new";
    case DiscoveryChange::kChanged: return "changed";
    case DiscoveryChange::kGone: return "gone";
  }
  return "changed";
}

namespace detail {

void DiscoverySink::SetSelf(const Guid& self) {
  std::lock_guard<std::mutex> lock(mutex_);
  self_ = self;
}

Guid DiscoverySink::self() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return self_;
}

void DiscoverySink::OnParticipant(DiscoveryChange change, const ParticipantInfo& info) {
  if (change == DiscoveryChange::kGone) return ParticipantGone(info.guid);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.guid.Participant() == self_.Participant()) return;
    const bool known = participants_.count(info.guid) > 0;
    if (change == DiscoveryChange::kNew && known) change = DiscoveryChange::kChanged;
    participants_[info.guid] = info;
  }
  changed_.notify_all();
  if (callbacks_.on_participant) callbacks_.on_participant(change, info);
}

void DiscoverySink::ParticipantGone(const Guid& guid) {
  ParticipantInfo gone;
  std::vector<EndpointInfo> endpoints;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = participants_.find(guid);
    gone = it != participants_.end() ? it->second : ParticipantInfo{guid, 0, {}, {}};
    if (it != participants_.end()) participants_.erase(it);
    for (auto* map : {&writers_, &readers_}) {
      for (auto e = map->begin(); e != map->end();) {
        if (e->second.participant == guid) {
          endpoints.push_back(e->second);
          e = map->erase(e);
        } else {
          ++e;
        }
      }
    }
  }
  changed_.notify_all();
  for (const auto& e : endpoints) Notify(DiscoveryChange::kGone, e);
  if (callbacks_.on_participant) callbacks_.on_participant(DiscoveryChange::kGone, gone);
}

void DiscoverySink::OnEndpoint(DiscoveryChange change, const EndpointInfo& info) {
  if (change == DiscoveryChange::kGone) return EndpointGone(info.kind, info.guid);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.participant.Participant() == self_.Participant()) return;
    auto& map = info.kind == EntityKind::kWriter ? writers_ : readers_;
    if (change == DiscoveryChange::kNew && map.count(info.guid) > 0) change = DiscoveryChange::kChanged;
    map[info.guid] = info;
  }
  changed_.notify_all();
  Notify(change, info);
}

void DiscoverySink::EndpointGone(EntityKind kind, const Guid& guid) {
  EndpointInfo gone;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& map = kind == EntityKind::kWriter ? writers_ : readers_;
    const auto it = map.find(guid);
    if (it == map.end()) return;
    gone = it->second;
    map.erase(it);
  }
  changed_.notify_all();
  Notify(DiscoveryChange::kGone, gone);
}

void DiscoverySink::Notify(DiscoveryChange change, const EndpointInfo& info) {
  if (callbacks_.on_endpoint) callbacks_.on_endpoint(change, info);
}

DiscoverySnapshot DiscoverySink::SnapshotLocked() const {
  DiscoverySnapshot s;
  for (const auto& [guid, p] : participants_) s.participants.push_back(p);
  for (const auto& [guid, e] : writers_) s.writers.push_back(e);
  for (const auto& [guid, e] : readers_) s.readers.push_back(e);
  const auto by_topic = [](const EndpointInfo& a, const EndpointInfo& b) {
    return std::tie(a.topic, a.guid) < std::tie(b.topic, b.guid);
  };
  std::sort(s.writers.begin(), s.writers.end(), by_topic);
  std::sort(s.readers.begin(), s.readers.end(), by_topic);
  return s;
}

DiscoverySnapshot DiscoverySink::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return SnapshotLocked();
}

bool DiscoverySink::WaitFor(const std::function<bool(const DiscoverySnapshot&)>& predicate,
                            Duration timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return predicate(SnapshotLocked()); });
}

}  // namespace detail

namespace {

std::unique_ptr<detail::DiscoveryImpl> CreateDiscovery(const ParticipantOptions& options,
                                                       detail::DiscoverySink& sink) {
  switch (options.vendor) {
    case Vendor::kFastDds: return fastdds::CreateDiscovery(options, sink);
    case Vendor::kCycloneDds: return cyclone::CreateDiscovery(options, sink);
  }
  return nullptr;  // unreachable: the switch is exhaustive (-Wswitch)
}

ParticipantOptions WithDefaultConfig(ParticipantOptions options) {
  if (options.config_file.empty()) options.config_file = DefaultConfigFile(options.vendor);
  return options;
}

}  // namespace

Discovery::Discovery(const ParticipantOptions& options, DiscoveryCallbacks callbacks)
    : sink_(std::make_unique<detail::DiscoverySink>(std::move(callbacks))) {
  options.Validate();
  impl_ = CreateDiscovery(WithDefaultConfig(options), *sink_);
}

Discovery::~Discovery() = default;

DiscoverySnapshot Discovery::Snapshot() const { return sink_->Snapshot(); }

bool Discovery::WaitFor(const std::function<bool(const DiscoverySnapshot&)>& predicate,
                        Duration timeout) const {
  return sink_->WaitFor(predicate, timeout);
}

Guid Discovery::self() const { return sink_->self(); }

}  // namespace overwatch::dds
