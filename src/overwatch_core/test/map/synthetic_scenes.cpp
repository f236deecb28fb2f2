#include "synthetic_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "overwatch/core/geometry/transform.hpp"
#include "robot_fixture.hpp"

namespace overwatch::map::scenes {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector2d Ahead(const Pose2D& robot, double distance_m, double lateral_m) {
  return geometry::TransformPoint(robot, Eigen::Vector2d(distance_m, lateral_m));
}

Wall WallAhead(const Pose2D& robot, double distance_m) {
  return {Ahead(robot, distance_m), Eigen::Vector2d(std::cos(robot.yaw_rad),
                                                    std::sin(robot.yaw_rad))};
}

double RangeToWall(const Eigen::Vector2d& from, double heading_rad, const Wall& wall) {
  const Eigen::Vector2d dir(std::cos(heading_rad), std::sin(heading_rad));
  const double closing = dir.dot(wall.normal);
  if (closing <= 1e-12) return kInf;
  return (wall.point - from).dot(wall.normal) / closing;
}

const robot::SonarLayout& AtrvJrSonar() { return AtrvJrConfig().sonar; }

SonarModel AtrvJrSonarModel() { return SonarModel::Of(AtrvJrSonar()); }

robot::SonarRing SonarRingFacing(const Pose2D& robot, const Wall& wall) {
  constexpr int kRaysPerCone = 51;
  const robot::SonarLayout& layout = AtrvJrSonar();
  robot::SonarRing ring;
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarMount& m = layout.mounts[i];
    const Pose2D s = geometry::Compose(robot, Pose2D{m.x_m, m.y_m, m.yaw_rad});
    double nearest = kInf;
    for (int k = 0; k < kRaysPerCone; ++k) {
      const double offset = layout.beam_width_rad * (k / (kRaysPerCone - 1.0) - 0.5);
      nearest = std::min(nearest, RangeToWall(s.position(), s.yaw_rad + offset, wall));
    }
    ring[i] = nearest < layout.max_range_m ? nearest : kInf;
  }
  return ring;
}

robot::LadarScan LadarScanFacing(const Pose2D& robot, const Wall& wall) {
  robot::LadarScan scan;
  scan.angle_min_rad = -M_PI / 2;
  scan.angle_increment_rad = M_PI / 180;
  scan.range_max_m = 8.0;
  for (int k = 0; k <= 180; ++k) {
    const double r = RangeToWall(robot.position(),
                                 robot.yaw_rad + scan.angle_min_rad + k * scan.angle_increment_rad,
                                 wall);
    scan.ranges_m.push_back(r < scan.range_max_m ? static_cast<float>(r)
                                                 : std::numeric_limits<float>::infinity());
  }
  return scan;
}

}  // namespace overwatch::map::scenes
