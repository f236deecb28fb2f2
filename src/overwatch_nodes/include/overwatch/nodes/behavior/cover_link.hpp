#pragma once
// The DDS side of shared cover (issue 12 §2) for one robot's behavior node: publishes the
// robot's cover sightings (Outputs::cover_outbox) on rt/map/cover, reads the other robots'
// sightings from the same topic (its own are skipped by name) and the map server's fused
// segments from rt/map/cover_segments (transient local: the latest set, even for a node that
// starts late). QoS: cover (sightings), map (segments), see overwatch/dds/qos.hpp.
// Samples the wire refuses (nodes/map/cover_wire.hpp: not a robot name, non-finite, beyond
// 10 km, range <= 0) are dropped and counted; which senders are teammates is the driver's
// business (BehaviorDriver::OnTeammateCover).
// Not thread-safe: call from the node's loop.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"

namespace overwatch::nodes {

struct CoverLinkCounts {
  std::uint64_t sent = 0;      // own sightings written
  std::uint64_t received = 0;  // others' sightings handed out by TakeOthers
  std::uint64_t own = 0;       // own sightings read back (skipped)
  std::map<std::string, std::uint64_t> defects;  // refused by the wire checks, by why
  std::uint64_t defective() const;
};

class CoverLink {
 public:
  // participant borrowed, outlives the link. Throws dds errors; std::invalid_argument for an
  // invalid robot name.
  CoverLink(const dds::Participant& participant, std::string robot);

  // This robot's new sightings; each is sent once, stamped as given.
  void Publish(const std::vector<map::CoverSighting>& sightings);
  // Other robots' sightings that arrived since the last call, in arrival order; defective
  // samples and this robot's own are left out (and counted).
  std::vector<map::CoverSighting> TakeOthers();
  // The newest fused set from the map server, if one arrived since the last call.
  std::optional<std::vector<map::CoverSegment>> TakeSegments();

  const CoverLinkCounts& counts() const { return counts_; }
  const dds::Writer<msgs::CoverSighting>& writer() const { return writer_; }
  const dds::Reader<msgs::CoverSighting>& reader() const { return reader_; }

 private:
  std::string robot_;
  dds::Writer<msgs::CoverSighting> writer_;
  dds::Reader<msgs::CoverSighting> reader_;
  dds::Reader<msgs::CoverSegments> segments_;
  CoverLinkCounts counts_;
};

}  // namespace overwatch::nodes
