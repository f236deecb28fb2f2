#include "overwatch/nodes/behavior/behavior_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "overwatch/core/behavior/end_slots.hpp"
#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::nodes {
namespace {

void RequireIn(const char* field, double v, double lo, double hi, bool lo_open) {
  if (!std::isfinite(v) || (lo_open ? v <= lo : v < lo) || v > hi) {
    throw std::invalid_argument(std::string("behavior ") + field + " = " + std::to_string(v) +
                                " out of range " + (lo_open ? "(" : "[") + std::to_string(lo) +
                                ", " + std::to_string(hi) + "]");
  }
}

const BehaviorNodeOptions& Validated(const BehaviorNodeOptions& options) {
  options.Validate();
  return options;
}

}  // namespace

void BehaviorNodeOptions::Validate() const {
  if (!protocol::IsRobotName(robot)) {
    throw std::invalid_argument("behavior robot '" + robot +
                                "': not a robot name ([a-z][a-z0-9_]{0,15})");
  }
  std::string list;
  for (const std::string& mate : team) list += (list.empty() ? "" : ",") + mate;
  if (team.empty() || team.size() > 4) {
    throw std::invalid_argument("behavior team '" + list +
                                "': 1 to 4 teammates (a team is 2 to 5 robots), got " +
                                std::to_string(team.size()));
  }
  for (std::size_t i = 0; i < team.size(); ++i) {
    const std::string& mate = team[i];
    const std::string why = !protocol::IsRobotName(mate) ? "not a robot name ([a-z][a-z0-9_]{0,15})"
                            : mate == robot              ? "is the robot itself"
                            : std::find(team.begin(), team.begin() + static_cast<long>(i), mate) !=
                                    team.begin() + static_cast<long>(i)
                                ? "named twice"
                                : "";
    if (!why.empty()) {
      throw std::invalid_argument("behavior team '" + list + "': '" + mate + "' " + why);
    }
  }
  RequireIn("behavior_hz", behavior_hz, 1.0, 1000.0, false);
  RequireIn("max_sim_time_s", max_sim_time_s, 0.0, 86400.0, true);
  RequireIn("linger_s", linger_s, 0.0, 60.0, false);
  RequireIn("companion_timeout_s", companion_timeout_s, 1.0, 86400.0, false);
  RequireIn("companion_silence_s", companion_silence_s, 2.0, 3600.0, false);
  RequireIn("endpoint_radius_m", endpoint_radius_m, 0.5, 10.0, false);
  if (beacon_facing_deg) RequireIn("beacon_facing_deg", *beacon_facing_deg, -360.0, 360.0, false);
  beacon_side_room.Validate("behavior.beacon_side_room");
}

BehaviorDriver::BehaviorDriver(const BehaviorNodeOptions& options,
                               std::unique_ptr<behavior::Controller> controller)
    : options_(Validated(options)),
      controller_(std::move(controller)),
      tick_(options.behavior_hz),
      team_(options.team, static_cast<std::int64_t>(options.companion_timeout_s * 1e9),
            static_cast<std::int64_t>(options.companion_silence_s * 1e9)) {
  if (!controller_) throw std::invalid_argument("behavior controller: must not be null");
}

void BehaviorDriver::OnFrame(int camera, robot::CameraFrame frame) {
  if (camera < 0 || camera >= robot::kNumCameras || !last_.want_frames[camera]) return;
  pending_.frames[camera] = std::move(frame);
}

void BehaviorDriver::OnLadar(robot::LadarScan scan) {
  if (options_.use_ladar) pending_.ladar = std::move(scan);
}

void BehaviorDriver::OnTeammateMessage(std::string_view teammate,
                                       const protocol::RobotMessage& message) {
  const auto& team = options_.team;
  if (std::find(team.begin(), team.end(), teammate) == team.end()) return;
  team_.OnMessage(teammate, message);
  pending_.inbox.push_back(message);
}

void BehaviorDriver::OnTeammateCover(std::vector<map::CoverSighting> sightings) {
  if (!options_.share_cover) return;
  const auto& team = options_.team;
  for (map::CoverSighting& s : sightings) {
    if (std::find(team.begin(), team.end(), s.robot) == team.end()) {
      ++cover_not_teammate_;
      continue;
    }
    pending_.cover_inbox.push_back(std::move(s));
  }
}

void BehaviorDriver::HandLostToBehavior() {
  for (std::string& name : team_.TakeNewlyLost()) {
    pending_.lost_teammates.push_back(std::move(name));
  }
}

std::optional<report::EndReason> BehaviorDriver::EndDue(std::int64_t now_ns) {
  const double t_s = static_cast<double>(now_ns) * 1e-9;
  if (last_.state == behavior::State::kEnd && team_.all_done()) {
    if (!done_since_ns_) done_since_ns_ = now_ns;
    if (static_cast<double>(now_ns - *done_since_ns_) * 1e-9 >= options_.linger_s) {
      return report::EndReason::kMissionDone;
    }
    return std::nullopt;
  }
  done_since_ns_.reset();
  if (Alone()) {
    return report::EndReason::kCompanionLost;
  }
  if (t_s >= options_.max_sim_time_s) return report::EndReason::kTimedOut;
  return std::nullopt;
}

DriverStep BehaviorDriver::Step(std::int64_t now_ns) {
  DriverStep step;
  if (ended_) return step;
  HandLostToBehavior();  // lost by liveliness or presumption since the last step
  if (Alone()) {
    // Alone now: end before the controller ticks again, so that no command computed on the
    // team's old picture is published (after a freeze, DDS may report the loss first).
    step.end = report::EndReason::kCompanionLost;
    ended_ = true;
    return step;
  }
  if (tick_.Due(now_ns)) {
    pending_.now_ns = now_ns;
    last_ = controller_->Step(pending_);
    pending_ = behavior::Inputs{};
    tick_.Done(now_ns);
    step.outputs = last_;
  }
  team_.OnTime(now_ns);
  HandLostToBehavior();  // lost by silence: at the next tick
  step.end = EndDue(now_ns);
  ended_ = step.end.has_value();
  return step;
}

std::unique_ptr<behavior::Controller> MakeMissionController(const BehaviorNodeOptions& options,
                                                            const robot::RobotConfig& config) {
  options.Validate();
  behavior::BehaviorOptions briefing;  // the defaults `overwatch mission` briefs with
  briefing.robot_name = options.robot;
  briefing.teammates = options.team;
  briefing.robot = config;
  briefing.share_cover = options.share_cover;
  briefing.endpoint_radius_m = behavior::TeamEndpointRadius(options.endpoint_radius_m,
                                                            options.team.size() + 1);
  if (options.beacon_facing_deg) {
    briefing.beacon_facing_rad = *options.beacon_facing_deg * M_PI / 180.0;
  }
  briefing.beacon_side_room = options.beacon_side_room;
  return behavior::MakeBoundingController(briefing);
}

}  // namespace overwatch::nodes
