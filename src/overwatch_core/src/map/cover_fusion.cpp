#include "overwatch/core/map/cover_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace overwatch::map {
namespace {

void InRange(double value, double lo, double hi, const char* name) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(std::string("cover fusion: ") + name + " must be in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                std::to_string(value));
  }
}

// Sighting i as a line: origin at its end a, unit direction, length, sigma.
struct Line {
  Eigen::Vector2d origin;
  Eigen::Vector2d dir;
  double length_m;
  double sigma_m;
};

Line LineOf(const CoverSighting& s, const CoverFusionOptions& options) {
  const Eigen::Vector2d d = s.b - s.a;
  return {s.a, d / d.norm(), d.norm(), options.SigmaM(s.range_m)};
}

double Perpendicular(const Line& line, const Eigen::Vector2d& p) {
  const Eigen::Vector2d v = p - line.origin;
  return std::abs(line.dir.x() * v.y() - line.dir.y() * v.x());
}

// Ends of `other` within the offset tolerance of `line`, and their extents overlapping or
// leaving a gap of at most max_gap_m.
bool NearLine(const Line& line, const Line& other, double tolerance_m, double max_gap_m) {
  const Eigen::Vector2d other_b = other.origin + other.length_m * other.dir;
  if (Perpendicular(line, other.origin) > tolerance_m) return false;
  if (Perpendicular(line, other_b) > tolerance_m) return false;
  const double t0 = line.dir.dot(other.origin - line.origin);
  const double t1 = line.dir.dot(other_b - line.origin);
  const double gap = std::max({0.0, std::min(t0, t1) - line.length_m, -std::max(t0, t1)});
  return gap <= max_gap_m;
}

bool Match(const Line& p, const Line& q, const CoverFusionOptions& options) {
  if (std::abs(p.dir.dot(q.dir)) < std::cos(options.max_angle_rad)) return false;
  const double tolerance =
      options.max_offset_m + 2.0 * std::hypot(p.sigma_m, q.sigma_m);
  return NearLine(p, q, tolerance, options.max_gap_m) && NearLine(q, p, tolerance, options.max_gap_m);
}

std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Groups of sighting indices linked by chains of matches, each group in index order.
std::vector<std::vector<std::size_t>> Clusters(const std::vector<Line>& lines,
                                               const CoverFusionOptions& options) {
  std::vector<std::size_t> parent(lines.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      if (Root(parent, i) != Root(parent, j) && Match(lines[i], lines[j], options)) {
        parent[Root(parent, j)] = Root(parent, i);
      }
    }
  }
  std::vector<std::vector<std::size_t>> by_root(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) by_root[Root(parent, i)].push_back(i);
  std::vector<std::vector<std::size_t>> clusters;
  for (auto& c : by_root) {
    if (!c.empty()) clusters.push_back(std::move(c));
  }
  return clusters;
}

// One extreme of a segment: t and cut flag of each sighting's end there.
struct EndObservation {
  double t;
  bool cut;
  double weight;
  double tolerance_m;
};

// The fused position of the low extreme (negate t for the high one), and whether it is cut.
std::pair<double, bool> FuseEnd(const std::vector<EndObservation>& ends) {
  double extreme = ends.front().t;
  for (const EndObservation& e : ends) extreme = std::min(extreme, e.t);
  double sum_w = 0;
  double sum_wt = 0;
  for (const EndObservation& e : ends) {
    if (e.cut || e.t > extreme + e.tolerance_m) continue;  // cut, or an occluded end inside
    sum_w += e.weight;
    sum_wt += e.weight * e.t;
  }
  if (sum_w == 0) return {extreme, true};
  return {sum_wt / sum_w, false};
}

CoverSegment FuseCluster(const std::vector<CoverSighting>& all,
                         const std::vector<std::size_t>& members,
                         const CoverFusionOptions& options) {
  // Weighted total least squares through every member's two ends.
  double sum_w = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (std::size_t i : members) {
    const double w = 1.0 / std::pow(options.SigmaM(all[i].range_m), 2);
    sum_w += 2 * w;
    centroid += w * (all[i].a + all[i].b);
  }
  centroid /= sum_w;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i : members) {
    const double w = 1.0 / std::pow(options.SigmaM(all[i].range_m), 2);
    for (const Eigen::Vector2d& p : {all[i].a, all[i].b}) {
      scatter += w * (p - centroid) * (p - centroid).transpose();
    }
  }
  const double angle =
      0.5 * std::atan2(2 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
  Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
  if (dir.x() < -1e-9 || (std::abs(dir.x()) <= 1e-9 && dir.y() < 0)) dir = -dir;

  std::vector<EndObservation> low;
  std::vector<EndObservation> high;
  CoverSegment segment;
  segment.nearest_range_m = std::numeric_limits<double>::infinity();
  for (std::size_t i : members) {
    const CoverSighting& s = all[i];
    const double sigma = options.SigmaM(s.range_m);
    const double w = 1.0 / (sigma * sigma);
    const double tolerance = options.max_gap_m + 2 * sigma;
    const double ta = dir.dot(s.a - centroid);
    const double tb = dir.dot(s.b - centroid);
    const bool a_low = ta <= tb;
    low.push_back({a_low ? ta : tb, a_low ? s.a_cut : s.b_cut, w, tolerance});
    high.push_back({-(a_low ? tb : ta), a_low ? s.b_cut : s.a_cut, w, tolerance});
    segment.robots.push_back(s.robot);
    segment.newest_ns = std::max(segment.newest_ns, s.stamp_ns);
    segment.nearest_range_m = std::min(segment.nearest_range_m, s.range_m);
  }
  const auto [t_low, low_cut] = FuseEnd(low);
  const auto [minus_t_high, high_cut] = FuseEnd(high);
  segment.a = centroid + t_low * dir;
  segment.b = centroid - minus_t_high * dir;
  segment.a_cut = low_cut;
  segment.b_cut = high_cut;
  segment.sigma_m = 1.0 / std::sqrt(0.5 * sum_w);
  segment.sightings = static_cast<int>(members.size());
  std::sort(segment.robots.begin(), segment.robots.end());
  segment.robots.erase(std::unique(segment.robots.begin(), segment.robots.end()),
                       segment.robots.end());
  return segment;
}

}  // namespace

std::string_view to_string(CoverOutcome o) {
  switch (o) {
    case CoverOutcome::kFused:
      return "FUSED";
    case CoverOutcome::kInvalid:
      return "INVALID";
    case CoverOutcome::kTooFar:
      return "TOO_FAR";
    case CoverOutcome::kTooShort:
      return "TOO_SHORT";
  }
  return "UNKNOWN";
}

void CoverFusionOptions::Validate() const {
  InRange(base_sigma_m, 1e-6, 1.0, "base_sigma_m");
  InRange(range_sigma_per_m2, 0.0, 1.0, "range_sigma_per_m2");
  InRange(max_range_m, 1e-6, 100.0, "max_range_m");
  InRange(max_angle_rad, 1e-6, 1.57, "max_angle_rad");
  InRange(max_offset_m, 0.0, 2.0, "max_offset_m");
  InRange(max_gap_m, 0.0, 2.0, "max_gap_m");
  InRange(min_length_m, 0.0, 5.0, "min_length_m");
  InRange(static_cast<double>(max_sightings), 1, 100000, "max_sightings");
}

CoverFusion::CoverFusion(const CoverFusionOptions& options) : options_(options) {
  options_.Validate();
}

CoverOutcome Check(const CoverSighting& s, const CoverFusionOptions& options) {
  const bool finite = s.a.allFinite() && s.b.allFinite() && std::isfinite(s.range_m);
  if (s.robot.empty() || !finite || s.range_m <= 0) return CoverOutcome::kInvalid;
  if (s.range_m > options.max_range_m) return CoverOutcome::kTooFar;
  if ((s.b - s.a).norm() < std::max(options.min_length_m, 1e-6)) return CoverOutcome::kTooShort;
  return CoverOutcome::kFused;
}

CoverOutcome CoverFusion::Add(const CoverSighting& s) {
  const CoverOutcome outcome = Check(s, options_);
  if (outcome != CoverOutcome::kFused) return outcome;
  if (sightings_.size() >= options_.max_sightings) sightings_.erase(sightings_.begin());
  sightings_.push_back(s);
  dirty_ = true;
  return CoverOutcome::kFused;
}

const std::vector<CoverSegment>& CoverFusion::Segments() const {
  if (dirty_) {
    segments_ = FuseCover(sightings_, options_);
    dirty_ = false;
  }
  return segments_;
}

std::vector<CoverSegment> FuseCover(const std::vector<CoverSighting>& sightings,
                                    const CoverFusionOptions& options) {
  std::vector<CoverSighting> valid;
  for (const CoverSighting& s : sightings) {
    if (Check(s, options) == CoverOutcome::kFused) valid.push_back(s);
  }
  std::vector<Line> lines;
  lines.reserve(valid.size());
  for (const CoverSighting& s : valid) lines.push_back(LineOf(s, options));
  std::vector<CoverSegment> segments;
  for (const auto& members : Clusters(lines, options)) {
    segments.push_back(FuseCluster(valid, members, options));
  }
  std::sort(segments.begin(), segments.end(), [](const CoverSegment& x, const CoverSegment& y) {
    if (x.length_m() != y.length_m()) return x.length_m() > y.length_m();
    return x.a.x() != y.a.x() ? x.a.x() < y.a.x() : x.a.y() < y.a.y();
  });
  return segments;
}

}  // namespace overwatch::map
