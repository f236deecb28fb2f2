#pragma once
// Shared vocabulary of the movement routines (ARL-MR-589 3.3). Each routine is a tick-driven
// sub-machine: Start(...) once, then Step(...) every tick until it reports kDone or kFailed (the
// seed's ReachedDestination / ProblemDetected). A routine only proposes a body-frame velocity;
// it never reads a clock (time comes from the WorldModel) and never sleeps.
#include <cstdint>
#include <optional>
#include <string_view>

#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/world_model.hpp"
#include "overwatch/robot/pose.hpp"

namespace overwatch::behavior {

enum class RoutineStatus : std::uint8_t { kRunning, kDone, kFailed };
std::string_view to_string(RoutineStatus s);

struct RoutineStep {
  Twist2D cmd;
  RoutineStatus status = RoutineStatus::kRunning;
};

// What every routine gets each tick. cruise_mps is the normal or the DANGER speed.
struct DriveContext {
  const WorldModel& world;
  const BehaviorOptions& options;
  double cruise_mps;
  double turn_radps;
};

// Yaw rate that turns the robot by error_rad (body frame, + = left), saturated at the context's
// turn rate, with a floor so a small error is still removed against friction.
double TurnRateFor(double error_rad, const DriveContext& ctx);

// The fastest forward speed that can still stop stop_m short of an obstacle free_m ahead.
double SpeedForClearance(double free_m, double stop_m, const DriveContext& ctx);

// SteerToward turns in place, without driving, while the target is this far off (60 degrees).
inline constexpr double kTurnInPlaceRad = 1.05;

// Steering toward a body-frame bearing at up to speed_mps: slows down while misaligned and only
// turns in place when the target is more than 60 degrees off. Adds a turn away from a side
// closer than min_side_clearance_m, then GuardPath.
Twist2D SteerToward(double bearing_rad, double speed_mps, const DriveContext& ctx);

// Half width of the corridor the robot sweeps driving straight on: its collision radius plus a
// 0.1 m margin.
double PathCorridorM(const BehaviorOptions& options);

// Keeps a forward command off what the sonar shows in the swept corridor (SonarView::FreeAhead):
// the speed can still stop 0.15 m short of it (under that the sonar sees nothing). What then
// holds the robot is StuckMonitor's business (recovery.hpp).
void GuardPath(const DriveContext& ctx, Twist2D& cmd);

// The command the safety layer lets through (LimitBySafety on the remembered obstacles, with
// the robot's radius, options.safety_margin_m, turn and deceleration limits); cmd itself when
// the layer is off (safety_margin_m 0). BoundingBehavior applies it to every command; a routine
// asks it to learn whether what it wants will be held back.
Twist2D SafeCommand(const DriveContext& ctx, const Twist2D& cmd);

// The body-frame heading nearest to bearing_rad, in steps of 15 degrees up to 90 either way
// (the side of prefer_sign first when two are as near), along which the swept corridor
// (PathCorridorM) is free of remembered obstacles (the obstacle memory: every echo of the last
// seconds, blind spots included) for lookahead_m: bearing_rad itself when it is free, nullopt
// when none is. For steering around what stands between the robot and a far goal instead of
// driving into it until GuardPath or the safety layer hold it.
std::optional<double> FreeHeading(const DriveContext& ctx, double bearing_rad, double lookahead_m,
                                  double prefer_sign);

// Robot still by its own odometry (what the hand-off requires before WATCHING is sent).
bool IsStill(const WorldModel& world);

// Seconds between two WorldModel times.
double ElapsedS(std::int64_t from_ns, std::int64_t to_ns);

}  // namespace overwatch::behavior
