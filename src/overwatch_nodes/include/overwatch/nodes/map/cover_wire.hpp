#pragma once
// Cover sightings and fused segments between the wire (overwatch_msgs CoverSighting,
// CoverSegments) and overwatch::map's structs, in one place for the map server and the behavior
// node's CoverLink. Frame "map" throughout. Nothing here throws.
#include <cstdint>
#include <optional>
#include <vector>

#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/msgs/all.hpp"

namespace overwatch::nodes {

msgs::CoverSighting ToCoverSightingMsg(const map::CoverSighting& sighting);
// Empty for a sample the fusion would reject as invalid (empty robot, non-finite values,
// range <= 0): anything may come from the wire.
std::optional<map::CoverSighting> ToCoverSighting(const msgs::CoverSighting& msg);

// Segments beyond the IDL bound (CoverSegments.segments, robots per segment) are left out,
// shortest first (they come longest first).
msgs::CoverSegments ToCoverSegmentsMsg(const std::vector<map::CoverSegment>& segments,
                                       std::int64_t stamp_ns);
std::vector<map::CoverSegment> ToCoverSegments(const msgs::CoverSegments& msg);

}  // namespace overwatch::nodes
