#pragma once
// Why BoundForward's cover choice (cover_choice.hpp) came out as it did: every wall it weighed
// (the own scan's and, with shared cover, the team's segments), what became of each, and the
// goal. One trace per FinishScan; the runners log it (the behavior node's JSON Lines log, record
// "cover_choice"; `overwatch mission` at --log-level debug), so a mission's bounds can be read
// back choice by choice. Filled only when a trace is asked for (a null trace costs nothing).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace overwatch::behavior {

enum class CoverSource : std::uint8_t {
  kOwn,   // this robot's cover scan
  kTeam,  // a fused team segment (TeamCover)
};
std::string_view to_string(CoverSource source);

// What became of a wall in the choice, in the order the rules test them.
enum class CoverVerdict : std::uint8_t {
  kChosen,
  kNotConsidered,   // team segment, but the own scan already gave a goal
  kUnconfirmed,     // team segment not Confirmed: never a goal (still an obstacle)
  kSameAsOwn,       // team segment that is a wall of the own scan (rejected from a nearer view)
  kFrameMismatch,   // team segment, but the team's copies of own walls are off by more than
                    // team_frame_tolerance_m (CoverChoiceTrace::team_frame_disagreement_m)
  kDegenerate,      // no goal beside it (zero length)
  kLittleProgress,  // the goal brings the robot less than min_progress_m closer
  kTooShort,        // bound under min_bound_m (the wall the robot is at)
  kTooLong,         // bound over max_bound_m
  kPathBlocked,     // the straight path crosses or passes too near a wall (blocked_by)
  kCrowded,         // the goal is within a teammate's keep-out
  kOutscored,       // usable, but another wall gave more progress
};
std::string_view to_string(CoverVerdict verdict);

struct TracedWall {
  CoverSource source = CoverSource::kOwn;
  Eigen::Vector2d near = Eigen::Vector2d::Zero();
  Eigen::Vector2d far = Eigen::Vector2d::Zero();
  // Team segments only: how many robots saw it, from how near, its fused sigma.
  std::size_t robots = 0;
  double nearest_range_m = 0;
  double sigma_m = 0;
  bool confirmed = false;
  // Filled when the wall got that far in the rules.
  std::optional<Eigen::Vector2d> goal;
  double progress_m = 0;
  double bound_m = 0;
  CoverVerdict verdict = CoverVerdict::kNotConsidered;
  std::optional<std::size_t> blocked_by;  // index into CoverChoiceTrace::walls
};

struct CoverChoiceTrace {
  Eigen::Vector2d self = Eigen::Vector2d::Zero();
  Eigen::Vector2d endpoint = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> teammates;
  std::vector<TracedWall> walls;  // own scan first, then the team's segments
  std::optional<std::size_t> chosen;  // index into walls; empty: no cover (to the waypoint)
  std::optional<Eigen::Vector2d> goal;
  // Team stage only (TeamFrameDisagreement), when some wall was seen by both.
  std::optional<double> team_frame_disagreement_m;
};

// One JSON object on one line (no newline), metres rounded to 1 mm, e.g.
//   {"self":[1.2,3.4],"endpoint":[..],"chosen":0,"source":"own","goal":[..],"walls":[{"src":"own",
//    "near":[..],"far":[..],"verdict":"CHOSEN","goal":[..],"progress":1.52,"bound":2.1},...]}
std::string ToJson(const CoverChoiceTrace& trace);

}  // namespace overwatch::behavior
