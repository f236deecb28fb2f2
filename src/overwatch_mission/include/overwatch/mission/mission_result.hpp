#pragma once
// The outcome of one mission run, as the report (mission_report.hpp) writes it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/mission/message_channel.hpp"
#include "overwatch/mission/mission_metrics.hpp"

namespace overwatch::mission {

struct RobotResult {
  std::string name;
  bool reached_endpoint = false;   // in END, within endpoint_radius_m of the beacon
  behavior::State final_state = behavior::State::kStart;
  int bounds = 0;                  // BOUND FORWARD episodes, the last one included
  double distance_m = 0;           // true path length
  int collisions = 0;
  double endpoint_distance_m = 0;  // final true distance to the beacon centre
  std::optional<double> end_time_s;
  Pose2D final_pose;               // ground truth
};

// Why a run failed; empty when it succeeded.
enum class FailureKind : std::uint8_t {
  kTimedOut,           // max sim time reached before every robot was in END
  kNotAtEndpoint,      // a robot is in END but too far from the beacon
  kCollision,
};
std::string_view to_string(FailureKind kind);

struct Failure {
  FailureKind kind;
  std::string robot;   // empty when not about one robot
  std::string detail;  // one line, for people
};

struct MissionResult {
  std::string arena;         // arena name
  std::string arena_file;
  std::uint64_t seed = 0;
  bool success = false;
  std::vector<Failure> failures;
  double sim_time_s = 0;
  double wall_time_s = 0;
  std::vector<RobotResult> robots;  // arena order
  double both_moving_s = 0;
  int bounds_in_cover = 0;
  int bounds_total = 0;             // intermediate bounds
  int danger_events = 0;            // DANGER episodes (see DangerResponse)
  int danger_messages = 0;
  std::vector<DangerResponse> danger_responses;
  std::vector<Bound> bounds;
  std::vector<Transition> transitions;
  std::vector<Collision> collisions;
  ChannelCounts messages;
  std::uint64_t frames_rendered = 0;  // camera frames the World rendered for the behaviors
  std::uint64_t behavior_steps = 0;   // Step calls, all robots
  std::string arena_map_png;             // empty when no out dir
  std::vector<std::string> frame_files;  // annotated frames written at state changes
};

}  // namespace overwatch::mission
