#pragma once
// The sonar ring and the line LADAR, ray-cast against the Scene (walls, cover, obstacles, other
// robots, intruders; never the sensing robot itself). Readings in metres.
#include <random>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/core/geometry/pose.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"
#include "overwatch/sim/sim_options.hpp"
#include "scene.hpp"

namespace overwatch::sim {

// One ring at `pose` (robot `robot` in the scene). Each sonar casts rays_per_cone rays across
// sonar::kBeamWidthRad and keeps the nearest hit. A hit closer than kMinRangeM reads kMinRangeM
// (the near field saturates, it does not vanish); beyond kMaxRangeM, or on a dropout, +inf.
sonar::SonarRing ReadSonar(const Scene& scene, const Pose2D& pose, int robot,
                           const SonarSimOptions& options, std::mt19937_64& rng);

// A scan from the LADAR at body (mount_forward_m, 0). Beam i points at angle_min + i * increment
// (body frame, CCW). No return: +inf. Disabled: empty ranges, range_max and angles still set.
behavior::LadarScan ReadLadar(const Scene& scene, const Pose2D& pose, int robot,
                              const LadarOptions& options, std::mt19937_64& rng);

}  // namespace overwatch::sim
