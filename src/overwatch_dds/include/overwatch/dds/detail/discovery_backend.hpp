#pragma once
// The seam between Discovery and the vendor backends: a backend turns its vendor's discovery
// data into ParticipantInfo / EndpointInfo and feeds a DiscoverySink. No vendor type here.
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>

#include "overwatch/dds/discovery.hpp"

namespace overwatch::dds::detail {

// Thread-safe store of what is discovered; runs the callbacks outside its lock.
class DiscoverySink {
 public:
  explicit DiscoverySink(DiscoveryCallbacks callbacks) : callbacks_(std::move(callbacks)) {}

  // Participants and endpoints of `self` are ignored.
  void SetSelf(const Guid& self);
  Guid self() const;
  // kGone for a participant also removes (and reports gone) its endpoints.
  void OnParticipant(DiscoveryChange change, const ParticipantInfo& info);
  void OnEndpoint(DiscoveryChange change, const EndpointInfo& info);
  // For kGone when a vendor gives only the GUID.
  void ParticipantGone(const Guid& guid);
  void EndpointGone(EntityKind kind, const Guid& guid);

  DiscoverySnapshot Snapshot() const;
  bool WaitFor(const std::function<bool(const DiscoverySnapshot&)>& predicate,
               Duration timeout) const;

 private:
  DiscoverySnapshot SnapshotLocked() const;
  void Notify(DiscoveryChange change, const EndpointInfo& info);

  const DiscoveryCallbacks callbacks_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Guid self_;
  std::map<Guid, ParticipantInfo> participants_;
  std::map<Guid, EndpointInfo> writers_;
  std::map<Guid, EndpointInfo> readers_;
};

class DiscoveryImpl {
 public:
  virtual ~DiscoveryImpl() = default;
};

}  // namespace overwatch::dds::detail

namespace overwatch::dds::fastdds {
std::unique_ptr<detail::DiscoveryImpl> CreateDiscovery(const ParticipantOptions& options,
                                                       detail::DiscoverySink& sink);
}
namespace overwatch::dds::cyclone {
std::unique_ptr<detail::DiscoveryImpl> CreateDiscovery(const ParticipantOptions& options,
                                                       detail::DiscoverySink& sink);
}
