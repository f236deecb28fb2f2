#pragma once
// The seam between the bounding-overwatch behavior and whatever runs it: the in-process mission
// runner (overwatch_mission) and the DDS behavior node (overwatch_nodes) fill the same Inputs and
// apply the same Outputs. The sensor types are the robot interface's (overwatch/robot/sensors.hpp):
// whatever robot::Robot a runner reads, its samples go in unchanged. Time is passed in; the
// behavior never reads a clock.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "overwatch/core/behavior/bound_phase.hpp"
#include "overwatch/core/behavior/cover_choice_trace.hpp"
#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/robot/sensors.hpp"

namespace overwatch::behavior {

// Figure 1 of ARL-MR-589.
enum class State : std::uint8_t { kStart, kBoundForward, kWatch, kEnd };
std::string_view to_string(State s);

// Everything new since the previous Step. Empty optionals mean "no new sample".
struct Inputs {
  std::int64_t now_ns = 0;                // the run's clock (sim time)
  std::optional<robot::SonarRing> sonar;  // metres, by sonar index
  std::optional<double> compass_yaw_rad;  // world yaw, noisy
  std::optional<Odometry2D> odometry;     // drifting
  std::array<std::optional<robot::CameraFrame>, robot::kNumCameras> frames;
  std::optional<robot::LadarScan> ladar;
  std::vector<protocol::RobotMessage> inbox;  // teammates' messages, in order per sender
  std::vector<map::CoverSighting> cover_inbox;  // teammates' cover sightings (rt/map/cover)
  // Teammates found gone since the previous Step (DDS liveliness lost; in process, the
  // runner's silencing hook). Names not in the team are ignored.
  std::vector<std::string> lost_teammates;
};

// Commands for this tick. The runner holds them until the next Step.
struct Outputs {
  Twist2D cmd_vel;                                // body frame
  std::array<double, robot::kNumCameras> pan_cmd_rad{};  // absolute pan targets, + = left
  std::vector<protocol::RobotMessage> outbox;     // to publish on this robot's line
  std::vector<map::CoverSighting> cover_outbox;   // this robot's new cover sightings, to share
  // Which cameras the behavior wants frames from at the next camera tick (the seed's GetImage
  // period: a runner may skip rendering or converting frames nobody reads).
  std::array<bool, robot::kNumCameras> want_frames{true, true};
  // The cover choice made on this tick, if any (one per bound's scan; cover_choice_trace.hpp).
  std::optional<CoverChoiceTrace> cover_choice;
  State state = State::kStart;
  bool state_changed = false;  // true on the tick a transition happened
  // In BOUND_FORWARD, the phase of the bound after this tick; kFinished in every other state
  // (a runner may log its changes: why a bound takes long is in them).
  BoundPhase bound_phase = BoundPhase::kFinished;
};

}  // namespace overwatch::behavior
