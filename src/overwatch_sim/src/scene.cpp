#include "scene.hpp"

#include <cmath>
#include <limits>

#include "geometry2d.hpp"

namespace overwatch::sim {
namespace {

constexpr double kPanelStandoffM = 0.003;  // the panel sits this far in front of its wall

WallSegment MakeWall(const Segment& s, Material m) {
  const Eigen::Vector2d d = (s.b - s.a).normalized();
  return {s.a, s.b, Eigen::Vector2d(-d.y(), d.x()), m};
}

// Seen from in front, `a` is the viewer's left end of the panel.
WallSegment MakePanel(const Endpoint& e) {
  const Eigen::Vector2d n = geo::Direction(e.facing_rad);
  const Eigen::Vector2d right(-n.y(), n.x());
  const Eigen::Vector2d c = e.at + kPanelStandoffM * n;
  return {c - 0.5 * e.width_m * right, c + 0.5 * e.width_m * right, n, Material::kPanel};
}

}  // namespace

Scene::Scene(const Arena& arena) : panel_(MakePanel(arena.endpoint)) {
  for (const auto& s : arena.BorderWalls()) walls_.push_back(MakeWall(s, Material::kWall));
  for (const auto& s : arena.obstacles) walls_.push_back(MakeWall(s, Material::kObstacle));
  for (const auto& s : arena.cover) walls_.push_back(MakeWall(s, Material::kCover));
}

namespace {

// One wall against the ray: the same expressions as geo::RaySegment (so the same t and u, bit for
// bit), but most walls are rejected from the signs of the numerators, before any division: t <= 0
// when t's numerator is 0 or differs in sign from the denominator, s < 0 when s's numerator (not
// tiny, so that the quotient cannot underflow to -0) differs in sign, and s > 1 when |s| > 2.
// True (with *t and *s) when the wall is hit nearer than best_t.
inline bool HitNearer(const WallRayTerms& w, const Eigen::Vector2d& dir, double best_t, double* t,
                      double* s) {
  const double denom = dir.x() * w.ab.y() - dir.y() * w.ab.x();
  if (std::abs(denom) < 1e-12) return false;  // parallel
  if (w.t_num == 0 || (w.t_num < 0) != (denom < 0)) return false;
  const double s_num = w.ao.x() * dir.y() - w.ao.y() * dir.x();
  if (std::abs(s_num) > 1e-300 && (s_num < 0) != (denom < 0)) return false;
  if (std::abs(s_num) > 2 * std::abs(denom)) return false;
  *t = w.t_num / denom;
  if (*t <= 1e-9 || !(*t < best_t)) return false;
  *s = s_num / denom;
  return !(*s < 0.0 || *s > 1.0);
}

// Updates best / best_t when the wall is hit nearer than best_t.
inline void CastOne(const WallRayTerms& w, const Eigen::Vector2d& dir, Material material,
                    std::optional<RayHit>& best, double& best_t) {
  double t = 0;
  double s = 0;
  if (!HitNearer(w, dir, best_t, &t, &s)) return;
  best_t = t;
  best = RayHit{t, material, w.index, s};
}

WallRayTerms TermsOf(const WallSegment& wall, const Eigen::Vector2d& origin, int index) {
  const Eigen::Vector2d ab = wall.b - wall.a;
  const Eigen::Vector2d ao = wall.a - origin;
  return {ab, ao, ao.x() * ab.y() - ao.y() * ab.x(), index};
}

}  // namespace

std::optional<RayHit> Scene::CastWalls(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                       double max_t_m) const {
  std::optional<RayHit> best;
  double best_t = max_t_m;
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    CastOne(TermsOf(walls_[i], origin, static_cast<int>(i)), dir, walls_[i].material, best,
            best_t);
  }
  return best;
}

void Scene::WallTermsFrom(const Eigen::Vector2d& origin, std::vector<WallRayTerms>& out) const {
  out.clear();
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const WallRayTerms terms = TermsOf(walls_[i], origin, static_cast<int>(i));
    if (terms.t_num != 0) out.push_back(terms);
  }
}

std::optional<RayHit> Scene::CastWalls(const std::vector<WallRayTerms>& terms,
                                       const Eigen::Vector2d& dir, double max_t_m) const {
  std::optional<RayHit> best;
  double best_t = max_t_m;
  for (const WallRayTerms& w : terms) {
    CastOne(w, dir, walls_[static_cast<std::size_t>(w.index)].material, best, best_t);
  }
  return best;
}

void Scene::CastWallOver(const WallRayTerms& w, const Eigen::Vector2d* dirs, int count,
                         double* best_t, int* best_index) {
  for (int k = 0; k < count; ++k) {
    double t = 0;
    double s = 0;
    if (HitNearer(w, dirs[k], best_t[k], &t, &s)) {
      best_t[k] = t;
      best_index[k] = w.index;
    }
  }
}

std::optional<RayHit> Scene::CastAll(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                     double max_t_m, int exclude_robot) const {
  std::optional<RayHit> best = CastWalls(origin, dir, max_t_m);
  double best_t = best ? best->t_m : max_t_m;
  for (std::size_t i = 0; i < cylinders_.size(); ++i) {
    const Cylinder& c = cylinders_[i];
    if (c.robot >= 0 && c.robot == exclude_robot) continue;
    const auto t = geo::RayCircle(origin, dir, c.center, c.radius_m);
    if (t && *t < best_t) {
      best_t = *t;
      best = RayHit{*t, c.material, static_cast<int>(i), 0};
    }
  }
  return best;
}

double Scene::Clearance(const Eigen::Vector2d& p, int exclude_robot) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& w : walls_) d = std::min(d, geo::PointSegmentDistance(p, w.a, w.b));
  for (const auto& c : cylinders_) {
    if (c.robot < 0 || c.robot == exclude_robot) continue;
    d = std::min(d, (p - c.center).norm() - c.radius_m);
  }
  return d;
}

}  // namespace overwatch::sim
