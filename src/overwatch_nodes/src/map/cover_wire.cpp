#include "overwatch/nodes/map/cover_wire.hpp"

#include <algorithm>
#include <cmath>

#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/dds/conversions.hpp"

namespace overwatch::nodes {
namespace {

bool InBounds(double v) { return std::isfinite(v) && std::abs(v) <= kMaxCoverCoordinateM; }

// A sighting and a segment carry the same ends: a, b and whether each is cut, as ax..by, a_cut
// and b_cut on the wire.
template <typename Wire, typename Core>
void PutEnds(const Core& c, Wire& w) {
  w.ax = c.a.x();
  w.ay = c.a.y();
  w.bx = c.b.x();
  w.by = c.b.y();
  w.a_cut = c.a_cut;
  w.b_cut = c.b_cut;
}

template <typename Core, typename Wire>
void TakeEnds(const Wire& w, Core& c) {
  c.a = {w.ax, w.ay};
  c.b = {w.bx, w.by};
  c.a_cut = w.a_cut;
  c.b_cut = w.b_cut;
}

map::CoverSighting Decoded(const msgs::CoverSighting& m) {
  map::CoverSighting s;
  s.robot = m.robot;
  s.stamp_ns = dds::ToNanoseconds(m.header.stamp);
  TakeEnds(m, s);
  s.range_m = m.range;
  return s;
}

}  // namespace

msgs::CoverSighting ToCoverSightingMsg(const map::CoverSighting& s) {
  msgs::CoverSighting m;
  m.header = dds::MakeHeader(s.stamp_ns, "map");
  m.robot = s.robot;
  PutEnds(s, m);
  m.range = s.range_m;
  return m;
}

std::string_view CoverSightingDefect(const msgs::CoverSighting& m) {
  if (!protocol::IsRobotName(m.robot)) return "robot is not a robot name";
  for (const double v : {m.ax, m.ay, m.bx, m.by, m.range}) {
    if (!std::isfinite(v)) return "non-finite value";
  }
  for (const double v : {m.ax, m.ay, m.bx, m.by}) {
    if (!InBounds(v)) return "coordinate beyond 10 km";
  }
  if (map::Check(Decoded(m), map::CoverFusionOptions{}) == map::CoverOutcome::kInvalid) {
    return "range not > 0";
  }
  return "";
}

std::optional<map::CoverSighting> ToCoverSighting(const msgs::CoverSighting& m) {
  if (!CoverSightingDefect(m).empty()) return std::nullopt;
  return Decoded(m);
}

msgs::CoverSegments ToCoverSegmentsMsg(const std::vector<map::CoverSegment>& segments,
                                       std::int64_t stamp_ns) {
  msgs::CoverSegments m;
  m.header = dds::MakeHeader(stamp_ns, "map");
  const std::size_t n = std::min(segments.size(), msgs::CoverSegments::kSegmentsMaxSize);
  for (std::size_t i = 0; i < n; ++i) {
    const map::CoverSegment& s = segments[i];
    msgs::CoverSegment w;
    PutEnds(s, w);
    w.sigma = s.sigma_m;
    w.sightings = static_cast<std::uint32_t>(s.sightings);
    const std::size_t robots = std::min(s.robots.size(), msgs::CoverSegment::kRobotsMaxSize);
    w.robots.assign(s.robots.begin(), s.robots.begin() + static_cast<std::ptrdiff_t>(robots));
    m.segments.push_back(std::move(w));
  }
  return m;
}

std::vector<map::CoverSegment> ToCoverSegments(const msgs::CoverSegments& m) {
  std::vector<map::CoverSegment> out;
  for (const msgs::CoverSegment& w : m.segments) {
    if (!InBounds(w.ax) || !InBounds(w.ay) || !InBounds(w.bx) || !InBounds(w.by) ||
        !std::isfinite(w.sigma)) {
      continue;
    }
    map::CoverSegment s;
    TakeEnds(w, s);
    s.sigma_m = w.sigma;
    s.sightings = static_cast<int>(std::min<std::uint32_t>(w.sightings, 1u << 30));
    s.robots = w.robots;
    s.newest_ns = dds::ToNanoseconds(m.header.stamp);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace overwatch::nodes
