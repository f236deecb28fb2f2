#pragma once
// Drives one movement routine against the TestWorld: senses, steps the routine, applies its
// command, until the routine stops running or a sim-time limit passes.
#include <functional>

#include "overwatch/core/behavior/eyes.hpp"
#include "overwatch/core/behavior/motion.hpp"
#include "overwatch/core/behavior/world_model.hpp"
#include "test_world.hpp"
#include "robot_fixture.hpp"

namespace overwatch::behavior::testing {

struct RoutineRig {
  static BehaviorOptions DefaultOptions() {
    BehaviorOptions o;
    o.robot_name = "r4";
    o.teammates = {"r5"};
    o.robot = AtrvJrConfig();
    return o;
  }

  RoutineRig(TestScene scene, Pose2D start)
      : options(DefaultOptions()), world(std::move(scene), start, options.robot), model(options) {
    Sense();
  }

  void Sense(bool frames = true) { model.Update(world.Sense({true, false}, frames)); }

  DriveContext Context() const {
    return DriveContext{model, options, options.normal_speed_mps, options.max_turn_rate_radps};
  }

  // Runs step() at 20 Hz (frames at 10 Hz) for at most limit_s; returns the last status.
  RoutineStatus Run(const std::function<RoutineStep(const DriveContext&)>& step, double limit_s) {
    RoutineStatus status = RoutineStatus::kRunning;
    for (int tick = 0; tick < static_cast<int>(limit_s * 20); ++tick) {
      const RoutineStep s = step(Context());
      status = s.status;
      Outputs out;
      out.cmd_vel = safety_layer ? SafeCommand(Context(), s.cmd) : s.cmd;
      out.pan_cmd_rad[0] = KeepEyesOnWaypoint(model, 0, options.robot.camera).value_or(0.0);
      world.Apply(out, 0.05);
      min_clearance_m = std::min(min_clearance_m, ClearanceOfWalls());
      Sense(tick % 2 == 1);
      if (status != RoutineStatus::kRunning) break;
    }
    return status;
  }

  // Distance from the robot's centre to the nearest wall (the sim's collision circle is 0.4).
  double ClearanceOfWalls() const {
    double best = 1e9;
    for (const TestWall& w : world_scene().walls) {
      const Eigen::Vector2d ab = w.b - w.a;
      const double u =
          std::clamp((world.pose().position() - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (world.pose().position() - (w.a + u * ab)).norm());
    }
    return best;
  }
  const TestScene& world_scene() const { return const_cast<TestWorld&>(world).scene(); }

  BehaviorOptions options;
  TestWorld world;
  WorldModel model;
  double min_clearance_m = 1e9;
  bool safety_layer = false;  // pass each command through SafeCommand, as BoundingBehavior does
};

}  // namespace overwatch::behavior::testing
