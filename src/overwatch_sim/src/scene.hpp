#pragma once
// What the sensors and the physics see: full-height wall segments (border, obstacles, cover),
// the endpoint panel, and upright cylinders (robots, intruders) that move every step.
// World frame, metres. The Scene owns copies of everything; it has no notion of time.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "overwatch/sim/arena.hpp"
#include "simd_level.hpp"

namespace overwatch::sim {

enum class Material : std::uint8_t { kWall, kObstacle, kCover, kPanel, kRobot, kIntruder };

struct WallSegment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  Eigen::Vector2d normal;  // unit, either side (rendering uses |cos|)
  Material material;
};

struct Cylinder {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_m = 0;
  double height_m = 0;
  std::array<std::uint8_t, 3> rgb{};
  Material material = Material::kRobot;
  int robot = -1;  // robot index for robots, -1 for intruders
};

struct RayHit {
  double t_m;        // distance along the (unit) ray
  Material material;
  int index;         // wall segment index, or cylinder index
  double u = 0;      // along the segment, 0 at a, 1 at b (segments only)
};

// The terms of a ray-wall intersection that depend on the ray's origin but not its direction
// (see Scene::WallTermsFrom).
struct WallRayTerms {
  Eigen::Vector2d ab;  // b - a
  Eigen::Vector2d ao;  // a - origin
  double t_num;        // cross(ao, ab): the distance along the ray times cross(dir, ab)
  int index;           // into walls()
};

class Scene {
 public:
  explicit Scene(const Arena& arena);

  const std::vector<WallSegment>& walls() const { return walls_; }
  const WallSegment& panel() const { return panel_; }
  const Eigen::Vector2d& panel_normal() const { return panel_.normal; }  // the visible side
  std::vector<Cylinder>& cylinders() { return cylinders_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }

  // Nearest full-height wall segment hit within max_t_m (the hits of geo::RaySegment, bit for
  // bit; ties go to the first wall).
  std::optional<RayHit> CastWalls(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                  double max_t_m) const;
  // The same for many rays from one origin: WallTermsFrom computes once what CastWalls would per
  // ray (walls through the origin's line, never hit, are left out); the cast then gives the same
  // hits as CastWalls(origin, dir, max_t_m).
  void WallTermsFrom(const Eigen::Vector2d& origin, std::vector<WallRayTerms>& out) const;
  std::optional<RayHit> CastWalls(const std::vector<WallRayTerms>& terms,
                                  const Eigen::Vector2d& dir, double max_t_m) const;
  // The same cast turned around: one wall against rays dirs[0, count). Calling it for every wall
  // of `terms` in order, with best_t[k] = max_t_m and best_index[k] = -1 first, leaves in
  // best_t[k] / best_index[k] (an index into walls()) CastWalls(terms, dirs[k], max_t_m)'s t_m
  // and index (or max_t_m / -1 when no hit); a wall may be skipped for a ray it cannot hit.
  // Every level (simd_level.hpp) leaves the same best_t and best_index.
  static void CastWallOver(const WallRayTerms& w, const Eigen::Vector2d* dirs, int count,
                           double* best_t, int* best_index, SimdLevel level = BestSimdLevel());
  // Nearest wall or cylinder hit, ignoring the cylinder of robot `exclude_robot`.
  std::optional<RayHit> CastAll(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                double max_t_m, int exclude_robot) const;
  // Distance from p to the nearest wall segment, and to the surface of every robot cylinder other
  // than exclude_robot (negative when inside one). Intruders are not obstacles for the physics.
  double Clearance(const Eigen::Vector2d& p, int exclude_robot) const;

 private:
  std::vector<WallSegment> walls_;
  WallSegment panel_;
  std::vector<Cylinder> cylinders_;
};

}  // namespace overwatch::sim
