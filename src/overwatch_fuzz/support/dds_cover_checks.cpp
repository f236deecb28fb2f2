// The cover topics' checks (dds_core_checks.hpp): the cover wire's decode (a defect named
// exactly when it refuses; otherwise the sample as sent), and its consumers on what it lets
// through: the fusion (finite segments out) and the map server's picture (drawing never
// throws or overflows: coordinates are bounded by kMaxCoverCoordinateM).
#include <cmath>
#include <string>

#include <opencv2/core.hpp>

#include "dds_core_checks.hpp"
#include "fuzz_check.hpp"
#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/core/map/map_snapshot.hpp"
#include "overwatch/core/map/occupancy_grid.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"

namespace overwatch::fuzz {
namespace {

bool Finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// What the map server does with fused segments: draws them on its picture (a small grid).
void Draw(const std::vector<map::CoverSegment>& segments) {
  map::GridOptions g;
  g.width_cells = 40;
  g.height_cells = 40;
  g.resolution_m = 0.25;
  const map::OccupancyGrid grid(g);
  cv::Mat rgb(g.height_cells * 2, g.width_cells * 2, CV_8UC3, cv::Scalar(255, 255, 255));
  map::DrawCoverSegments(rgb, grid, segments, 2);
}

}  // namespace

void CheckToCore(const msgs::CoverSighting& m) {
  CheckStamp(m.header.stamp);
  const std::string defect(nodes::CoverSightingDefect(m));
  const std::optional<map::CoverSighting> s = nodes::ToCoverSighting(m);
  OW_FUZZ_CHECK(s.has_value() == defect.empty(), "CoverSighting: defect '" + defect + "'");
  if (!s) return;
  OW_FUZZ_CHECK(s->robot == m.robot && s->a.x() == m.ax && s->a.y() == m.ay &&
                    s->b.x() == m.bx && s->b.y() == m.by && s->a_cut == m.a_cut &&
                    s->b_cut == m.b_cut && s->range_m == m.range &&
                    s->stamp_ns == dds::ToNanoseconds(m.header.stamp),
                "CoverSighting: not the sample as sent");
  // Fused with a copy of itself moved along its line, as a second robot would see it.
  map::CoverSighting twin = *s;
  twin.robot = "twin";
  twin.a += 0.01 * (s->b - s->a);
  twin.b += 0.01 * (s->b - s->a);
  map::CoverFusion fusion;
  fusion.Add(*s);
  fusion.Add(twin);
  for (const map::CoverSegment& seg : fusion.Segments()) {
    OW_FUZZ_CHECK(Finite(seg.a) && Finite(seg.b) && std::isfinite(seg.sigma_m),
                  "CoverFusion: a non-finite segment from finite sightings");
  }
  Draw(fusion.Segments());
}

void CheckToCore(const msgs::CoverSegments& m) {
  CheckStamp(m.header.stamp);
  const std::vector<map::CoverSegment> segments = nodes::ToCoverSegments(m);
  OW_FUZZ_CHECK(segments.size() <= m.segments.size(), "CoverSegments: more out than in");
  for (const map::CoverSegment& s : segments) {
    OW_FUZZ_CHECK(Finite(s.a) && Finite(s.b) && std::isfinite(s.sigma_m) &&
                      s.a.cwiseAbs().maxCoeff() <= nodes::kMaxCoverCoordinateM &&
                      s.b.cwiseAbs().maxCoeff() <= nodes::kMaxCoverCoordinateM,
                  "CoverSegments: a segment out of bounds let in");
  }
  Draw(segments);
}

}  // namespace overwatch::fuzz
