#pragma once
// Cover sightings and fused segments between the wire (overwatch_msgs CoverSighting,
// CoverSegments) and overwatch::map's structs, in one place for the map server and the behavior
// node's CoverLink. Frame "map" throughout. Nothing here throws.
//
// Anything may come from the wire. A sighting is refused (CoverSightingDefect names why) when
// its robot is not a robot name, a value is not finite, a coordinate is beyond
// kMaxCoverCoordinateM from the map origin, or its range is not > 0; the fusion's own rejections
// (too far, too short) are outcomes, not defects. Which robots a receiver accepts (its team, the
// map's robots) is the receiver's business.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/msgs/all.hpp"

namespace overwatch::nodes {

// 10 km: far beyond any arena, and small enough that the fusion's sums of squares stay exact to
// well under a millimetre.
inline constexpr double kMaxCoverCoordinateM = 1.0e4;

msgs::CoverSighting ToCoverSightingMsg(const map::CoverSighting& sighting);
// "" when the sample can be used; else what is wrong with it, e.g. "non-finite value".
std::string_view CoverSightingDefect(const msgs::CoverSighting& msg);
// Empty exactly when CoverSightingDefect is not "".
std::optional<map::CoverSighting> ToCoverSighting(const msgs::CoverSighting& msg);

// Segments beyond the IDL bound (CoverSegments.segments, robots per segment) are left out,
// shortest first (they come longest first).
msgs::CoverSegments ToCoverSegmentsMsg(const std::vector<map::CoverSegment>& segments,
                                       std::int64_t stamp_ns);
// Segments with a non-finite or out-of-bounds end or sigma are left out.
std::vector<map::CoverSegment> ToCoverSegments(const msgs::CoverSegments& msg);

// For counted warnings: true when a count went from `before` to `after` past a power of two
// (the 1st, 2nd, 4th, 8th... occurrence), so that a flood of bad samples logs a few lines, each
// with the count so far.
inline bool WarnDue(std::uint64_t before, std::uint64_t after) {
  for (std::uint64_t p = 1; p != 0 && p <= after; p <<= 1) {
    if (p > before) return true;
  }
  return false;
}

}  // namespace overwatch::nodes
