#include "overwatch/core/behavior/rotate_into_wall.hpp"

#include <cmath>
#include <utility>

#include "overwatch/core/vision/bearing.hpp"

namespace overwatch::behavior {
namespace {

constexpr double kSquareUpMinRad = 0.05;  // corrections below this are noise
constexpr double kSquareUpMaxRad = 0.35;  // corrections above this are not this wall
constexpr double kSideMaxM = 1.5;

// The two sonars of a side whose beams are perpendicular to it, aft one first.
std::pair<int, int> PerpendicularPair(const robot::SonarLayout& layout, bool left) {
  int aft = -1;
  int fore = -1;
  const double want = left ? 1.5708 : -1.5708;
  const auto x_of = [&layout](int i) { return layout.mounts[static_cast<std::size_t>(i)].x_m; };
  for (int i = 0; i < robot::kNumSonars; ++i) {
    const robot::SonarMount& m = layout.mounts[static_cast<std::size_t>(i)];
    if (std::abs(m.yaw_rad - want) > 0.01) continue;
    if (aft < 0 || m.x_m < x_of(aft)) aft = i;
    if (fore < 0 || m.x_m > x_of(fore)) fore = i;
  }
  return {aft, fore};
}

}  // namespace

void RotateIntoWall::Start(double heading_rad, bool wall_on_left, std::int64_t now_ns) {
  phase_ = Phase::kCoarse;
  wall_on_left_ = wall_on_left;
  turn_.StartHeading(heading_rad, now_ns);
}

std::optional<double> RotateIntoWall::SonarCorrection(const WorldModel& world) const {
  const robot::SonarLayout& layout = world.sonar().layout();
  const auto [aft, fore] = PerpendicularPair(layout, wall_on_left_);
  if (aft < 0 || fore < 0 || aft == fore) return std::nullopt;
  const double a = world.sonar().reading(aft);
  const double f = world.sonar().reading(fore);
  if (!(a < kSideMaxM) || !(f < kSideMaxM)) return std::nullopt;
  const double dx = layout.mounts[static_cast<std::size_t>(fore)].x_m -
                    layout.mounts[static_cast<std::size_t>(aft)].x_m;
  // The wall closing in ahead means the robot points into it: turn away from it.
  const double toward_wall = std::atan2(a - f, dx);
  const double correction = wall_on_left_ ? -toward_wall : toward_wall;
  if (std::abs(correction) < kSquareUpMinRad || std::abs(correction) > kSquareUpMaxRad) {
    return std::nullopt;
  }
  return correction;
}

RoutineStep RotateIntoWall::Step(const DriveContext& ctx) {
  RoutineStep step = turn_.Step(ctx);
  if (step.status != RoutineStatus::kDone || phase_ == Phase::kFinal) return step;
  if (phase_ == Phase::kCoarse) {
    phase_ = Phase::kSquareUp;
    if (const std::optional<double> correction = SonarCorrection(ctx.world)) {
      turn_.StartHeading(vision::WrapAngle(ctx.world.pose().yaw_rad + *correction),
                         ctx.world.now_ns());
      phase_ = Phase::kFinal;
      return {{}, RoutineStatus::kRunning};
    }
  }
  return {{}, RoutineStatus::kDone};
}

}  // namespace overwatch::behavior
