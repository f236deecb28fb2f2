#include "range_sensors.hpp"

#include <cmath>
#include <limits>

#include "geometry2d.hpp"
#include "rng.hpp"

namespace overwatch::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Nearest hit over a fan of rays centred on axis_rad (world), or +inf.
double NearestInCone(const Scene& scene, const Eigen::Vector2d& origin, double axis_rad,
                     const robot::SonarLayout& layout, int rays, int robot) {
  double nearest = kInf;
  for (int k = 0; k < rays; ++k) {
    const double offset =
        rays == 1 ? 0.0 : layout.beam_width_rad * (static_cast<double>(k) / (rays - 1) - 0.5);
    const auto hit = scene.CastAll(origin, geo::Direction(axis_rad + offset), layout.max_range_m,
                                   robot);
    if (hit) nearest = std::min(nearest, hit->t_m);
  }
  return nearest;
}

// Nearest point of anything in the cone (see geo::SegmentInSector), or +inf.
double NearestInConeExact(const Scene& scene, const Eigen::Vector2d& origin, double axis_rad,
                          const robot::SonarLayout& layout, int robot) {
  const double half = layout.beam_width_rad / 2;
  std::optional<double> nearest;
  const auto keep = [&nearest](std::optional<double> t) {
    if (t && (!nearest || *t < *nearest)) nearest = t;
  };
  for (const WallSegment& w : scene.walls()) {
    keep(geo::SegmentInSector(origin, axis_rad, half, w.a, w.b));
  }
  for (const Cylinder& c : scene.cylinders()) {
    if (c.robot >= 0 && c.robot == robot) continue;
    keep(geo::DiskInSector(origin, axis_rad, half, c.center, c.radius_m));
  }
  return nearest && *nearest < layout.max_range_m ? *nearest : kInf;
}

}  // namespace

robot::SonarRing ReadSonar(const Scene& scene, const Pose2D& pose, int robot,
                           const robot::SonarLayout& layout, const SonarSimOptions& options,
                           std::mt19937_64& rng) {
  robot::SonarRing ring{};
  std::bernoulli_distribution dropout(options.dropout_probability);
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarMount& m = layout.mounts[static_cast<std::size_t>(i)];
    const Eigen::Vector2d origin = geo::BodyToWorld(pose.position(), pose.yaw_rad, {m.x_m, m.y_m});
    const double axis = pose.yaw_rad + m.yaw_rad;
    double range = options.exact_cone
                       ? NearestInConeExact(scene, origin, axis, layout, robot)
                       : NearestInCone(scene, origin, axis, layout, options.rays_per_cone, robot);
    const double sigma = options.noise_sigma_m + options.noise_sigma_fraction * range;
    const double noise = Gauss(rng, std::isfinite(sigma) ? sigma : 0.0);
    const bool lost = dropout(rng);
    if (std::isfinite(range)) range = std::max(layout.min_range_m, range + noise);
    ring[static_cast<std::size_t>(i)] = (lost || range >= layout.max_range_m) ? kInf : range;
  }
  return ring;
}

robot::LadarScan ReadLadar(const Scene& scene, const Pose2D& pose, int robot,
                           const robot::LadarConfig& ladar, const LadarSimOptions& options,
                           std::mt19937_64& rng) {
  robot::LadarScan scan;
  if (!ladar.fitted) return scan;
  scan.angle_min_rad = -0.5 * ladar.fov_rad;
  scan.angle_increment_rad = ladar.fov_rad / (ladar.beams - 1);
  scan.range_max_m = ladar.range_max_m;
  const Eigen::Vector2d origin =
      geo::BodyToWorld(pose.position(), pose.yaw_rad, {ladar.mount_forward_m, 0.0});
  scan.ranges_m.resize(static_cast<std::size_t>(ladar.beams));
  for (int i = 0; i < ladar.beams; ++i) {
    const double angle = pose.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    const auto hit = scene.CastAll(origin, geo::Direction(angle), ladar.range_max_m, robot);
    double range = hit ? hit->t_m + Gauss(rng, options.noise_sigma_m) : kInf;
    if (range < ladar.range_min_m || range > ladar.range_max_m) range = kInf;
    scan.ranges_m[static_cast<std::size_t>(i)] = static_cast<float>(range);
  }
  return scan;
}

}  // namespace overwatch::sim
