#pragma once
// The DDS side of shared cover (issue 12 §2) for one robot's behavior node: publishes the
// robot's cover sightings (Outputs::cover_outbox) on rt/map/cover, reads its teammates'
// sightings from the same topic (Inputs::cover_inbox; its own are skipped by name) and the map
// server's fused segments from rt/map/cover_segments (transient local: the latest set, even for
// a node that starts late). QoS: cover (sightings), map (segments), see overwatch/dds/qos.hpp.
// Not thread-safe: call from the node's loop. Wire conversions: nodes/map/cover_wire.hpp.
#include <optional>
#include <string>
#include <vector>

#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"

namespace overwatch::nodes {

class CoverLink {
 public:
  // participant borrowed, outlives the link. Throws dds errors; std::invalid_argument for an
  // invalid robot name.
  CoverLink(const dds::Participant& participant, std::string robot);

  // This robot's new sightings; each is sent once, stamped as given.
  void Publish(const std::vector<map::CoverSighting>& sightings);
  // Teammates' sightings that arrived since the last call, in arrival order; invalid samples
  // and this robot's own are left out.
  std::vector<map::CoverSighting> TakeTeammates();
  // The newest fused set from the map server, if one arrived since the last call.
  std::optional<std::vector<map::CoverSegment>> TakeSegments();

  const dds::Writer<msgs::CoverSighting>& writer() const { return writer_; }
  const dds::Reader<msgs::CoverSighting>& reader() const { return reader_; }

 private:
  std::string robot_;
  dds::Writer<msgs::CoverSighting> writer_;
  dds::Reader<msgs::CoverSighting> reader_;
  dds::Reader<msgs::CoverSegments> segments_;
};

}  // namespace overwatch::nodes
