#include "overwatch/core/behavior/behavior_options.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/util/require.hpp"

namespace overwatch::behavior {
namespace {

// Throws "BehaviorOptions.<field> = <value>: must be in [lo, hi]" unless lo <= value <= hi.
void InRange(double value, double lo, double hi, const char* field) {
  util::RequireInRange(std::string("BehaviorOptions.") + field, value, util::Range::Closed(lo, hi));
}

}  // namespace

double BehaviorOptions::EndRange() const {
  return std::min(end_range_m, 2.0 / 3.0 * endpoint_radius_m);
}

void BehaviorOptions::Validate() const {
  if (!protocol::IsRobotName(robot_name)) {
    throw std::invalid_argument("robot_name '" + robot_name +
                                "' is not a robot name ([a-z][a-z0-9_]{0,15})");
  }
  if (teammates.empty() || teammates.size() > 4) {
    throw std::invalid_argument("teammates: a team is 2 to 5 robots, got " +
                                std::to_string(teammates.size()) + " teammate(s)");
  }
  for (std::size_t i = 0; i < teammates.size(); ++i) {
    const std::string& mate = teammates[i];
    const bool repeated = std::find(teammates.begin(), teammates.begin() + static_cast<long>(i),
                                    mate) != teammates.begin() + static_cast<long>(i);
    if (!protocol::IsRobotName(mate) || mate == robot_name || repeated) {
      throw std::invalid_argument("teammates: '" + mate +
                                  "' must be a robot name, not robot_name, and not repeated");
    }
  }
  InRange(beacon_side_m, 0.05, 5.0, "beacon_side_m");
  InRange(endpoint_radius_m, 0.5, 10.0, "endpoint_radius_m");
  InRange(end_range_m, 0.3, 10.0, "end_range_m");
  InRange(end_lateral_m, 0.0, end_range_m, "end_lateral_m");
  if (beacon_facing_rad) InRange(*beacon_facing_rad, -7.0, 7.0, "beacon_facing_rad");
  beacon_side_room.Validate("BehaviorOptions.beacon_side_room");
  InRange(normal_speed_mps, 0.05, 2.0, "normal_speed_mps");
  InRange(danger_speed_mps, normal_speed_mps, 3.0, "danger_speed_mps");
  InRange(danger_hold_s, 0.5, 120.0, "danger_hold_s");
  InRange(max_turn_rate_radps, 0.1, 3.0, "max_turn_rate_radps");
  InRange(approach_gain_per_s, 0.1, 5.0, "approach_gain_per_s");
  InRange(safe_distance_m, 0.15, 2.0, "safe_distance_m");
  InRange(wall_stop_m, 0.15, 2.0, "wall_stop_m");
  InRange(open_clearance_m, safe_distance_m, 5.0, "open_clearance_m");
  InRange(cover_offset_m, 0.3, 2.0, "cover_offset_m");
  InRange(cover_inset_m, 0.0, 2.0, "cover_inset_m");
  InRange(min_side_clearance_m, 0.0, 1.0, "min_side_clearance_m");
  InRange(safety_margin_m, 0.0, 0.5, "safety_margin_m");
  InRange(min_progress_m, 0.0, 10.0, "min_progress_m");
  InRange(max_bound_m, 1.0, 100.0, "max_bound_m");
  InRange(scan_pan_offset_rad, 0.0, 1.5, "scan_pan_offset_rad");
  InRange(start_tie_tolerance_m, 0.0, 10.0, "start_tie_tolerance_m");
  InRange(stopped_hold_s, 0.0, 5.0, "stopped_hold_s");
  InRange(routine_timeout_s, 5.0, 600.0, "routine_timeout_s");
  robot.Validate();
  // The robot's speed limits (its robot config): the behavior never plans to drive or turn
  // faster than its base can, so a slower robot is rejected here, not silently clamped.
  InRange(danger_speed_mps, normal_speed_mps, robot.base.max_speed_mps, "danger_speed_mps");
  InRange(max_turn_rate_radps, 0.1, robot.base.max_yaw_rate_radps, "max_turn_rate_radps");
  messages.Validate();
}

}  // namespace overwatch::behavior
