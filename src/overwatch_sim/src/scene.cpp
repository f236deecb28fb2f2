#include "scene.hpp"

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

std::optional<RayHit> Scene::CastWalls(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                       double max_t_m) const {
  std::optional<RayHit> best;
  double best_t = max_t_m;
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    double u = 0;
    const auto t = geo::RaySegment(origin, dir, walls_[i].a, walls_[i].b, &u);
    if (t && *t < best_t) {
      best_t = *t;
      best = RayHit{*t, walls_[i].material, static_cast<int>(i), u};
    }
  }
  return best;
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
