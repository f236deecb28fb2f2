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
                     int rays, int robot) {
  double nearest = kInf;
  for (int k = 0; k < rays; ++k) {
    const double offset =
        rays == 1 ? 0.0 : sonar::kBeamWidthRad * (static_cast<double>(k) / (rays - 1) - 0.5);
    const auto hit = scene.CastAll(origin, geo::Direction(axis_rad + offset), sonar::kMaxRangeM,
                                   robot);
    if (hit) nearest = std::min(nearest, hit->t_m);
  }
  return nearest;
}

}  // namespace

sonar::SonarRing ReadSonar(const Scene& scene, const Pose2D& pose, int robot,
                           const SonarSimOptions& options, std::mt19937_64& rng) {
  sonar::SonarRing ring{};
  std::bernoulli_distribution dropout(options.dropout_probability);
  for (int i = 0; i < sonar::kNumSonars; ++i) {
    const sonar::SonarMount& m = sonar::kSonarLayout[static_cast<std::size_t>(i)];
    const Eigen::Vector2d origin = geo::BodyToWorld(pose.position(), pose.yaw_rad, {m.x_m, m.y_m});
    double range = NearestInCone(scene, origin, pose.yaw_rad + m.yaw_rad, options.rays_per_cone,
                                 robot);
    const double sigma = options.noise_sigma_m + options.noise_sigma_fraction * range;
    const double noise = Gauss(rng, std::isfinite(sigma) ? sigma : 0.0);
    const bool lost = dropout(rng);
    if (std::isfinite(range)) range = std::max(sonar::kMinRangeM, range + noise);
    ring[static_cast<std::size_t>(i)] = (lost || range >= sonar::kMaxRangeM) ? kInf : range;
  }
  return ring;
}

behavior::LadarScan ReadLadar(const Scene& scene, const Pose2D& pose, int robot,
                              const LadarOptions& options, std::mt19937_64& rng) {
  behavior::LadarScan scan;
  scan.angle_min_rad = -0.5 * options.fov_rad;
  scan.angle_increment_rad = options.fov_rad / (options.beams - 1);
  scan.range_max_m = options.range_max_m;
  if (!options.enabled) return scan;
  const Eigen::Vector2d origin =
      geo::BodyToWorld(pose.position(), pose.yaw_rad, {options.mount_forward_m, 0.0});
  scan.ranges_m.resize(static_cast<std::size_t>(options.beams));
  for (int i = 0; i < options.beams; ++i) {
    const double angle = pose.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    const auto hit = scene.CastAll(origin, geo::Direction(angle), options.range_max_m, robot);
    double range = hit ? hit->t_m + Gauss(rng, options.noise_sigma_m) : kInf;
    if (range < options.range_min_m || range > options.range_max_m) range = kInf;
    scan.ranges_m[static_cast<std::size_t>(i)] = static_cast<float>(range);
  }
  return scan;
}

}  // namespace overwatch::sim
