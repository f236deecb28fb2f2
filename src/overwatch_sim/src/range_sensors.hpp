#pragma once
// The sonar ring (cones) and the line LADAR (rays), cast against the Scene (walls, cover,
// obstacles, other robots, intruders; never the sensing robot itself). Readings in metres.
#include <random>

#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/robot_config.hpp"
#include "overwatch/robot/sensors.hpp"
#include "overwatch/sim/sim_options.hpp"
#include "scene.hpp"

namespace overwatch::sim {

// One ring at `pose` (robot `robot` in the scene), transducers at layout.mounts. Each sonar reads
// the nearest point of anything inside its cone of layout.beam_width_rad (options.exact_cone), or
// casts rays_per_cone rays across the cone and keeps the nearest hit (a thin thing between two
// rays, such as a wall end seen edge-on, is then missed). A hit closer than
// layout.min_range_m reads min_range_m (the near field saturates, it does not vanish); beyond
// layout.max_range_m, or on a dropout, +inf.
robot::SonarRing ReadSonar(const Scene& scene, const Pose2D& pose, int robot,
                           const robot::SonarLayout& layout, const SonarSimOptions& options,
                           std::mt19937_64& rng);

// A scan from the LADAR at body (ladar.mount_forward_m, 0). Beam i points at
// angle_min + i * increment (body frame, CCW). No return: +inf. Not fitted: an empty scan.
robot::LadarScan ReadLadar(const Scene& scene, const Pose2D& pose, int robot,
                           const robot::LadarConfig& ladar, const LadarSimOptions& options,
                           std::mt19937_64& rng);

}  // namespace overwatch::sim
