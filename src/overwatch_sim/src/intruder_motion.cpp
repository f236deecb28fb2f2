#include "intruder_motion.hpp"

#include <cmath>

namespace overwatch::sim {
namespace {

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

Eigen::Vector2d PointAt(const std::vector<Eigen::Vector2d>& path, double s) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double leg = (path[i] - path[i - 1]).norm();
    if (s <= leg && leg > 0) return path[i - 1] + (s / leg) * (path[i] - path[i - 1]);
    s -= leg;
  }
  return path.back();
}

}  // namespace

Eigen::Vector2d IntruderPosition(const Intruder& intruder, double time_s) {
  const double length = PathLength(intruder.path);
  const double travelled = intruder.speed_mps * std::max(0.0, time_s - intruder.start_s);
  if (length <= 0 || travelled <= 0) return intruder.path.front();
  if (intruder.mode == PathMode::kStop) return PointAt(intruder.path, std::min(travelled, length));
  const double phase = std::fmod(travelled, 2.0 * length);  // out and back
  return PointAt(intruder.path, phase <= length ? phase : 2.0 * length - phase);
}

}  // namespace overwatch::sim
