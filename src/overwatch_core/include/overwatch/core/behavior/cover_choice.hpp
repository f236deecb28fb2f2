#pragma once
// BoundForward's choice of the next usable wall (ARL-MR-589 3.3.6), from the cover pieces the
// cameras saw. The goal is a spot beside the wall, offset_m from it on the robot's side and
// inset_m inside the end nearer the endpoint; when some spot along that side is hidden from the
// endpoint by the wall, the first such spot is taken instead. Usable: the bound brings the robot
// min_progress_m closer to the endpoint (the wall is between the robot and the endpoint, in
// distance), is no longer than max_bound_m (how far the watcher can still see the mover), does
// pass within path_clearance_m of any seen wall, and the spot is clear of every teammate. The most progress wins, a
// hidden spot counting hidden_bonus_m extra. All positions in the odometry frame, metres.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/cover_choice_trace.hpp"
#include "overwatch/core/map/cover_fusion.hpp"

namespace overwatch::behavior {

// A wall piece on the floor: near is the end nearer the endpoint.
struct WallSegment {
  Eigen::Vector2d near = Eigen::Vector2d::Zero();
  Eigen::Vector2d far = Eigen::Vector2d::Zero();
};

struct CoverGoal {
  WallSegment wall;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // where the robot's centre should stop
  double face_heading_rad = 0;  // along the wall toward wall.near (RotateIntoWall's target)
  bool wall_on_left = true;     // side the wall is on once facing face_heading_rad
  bool hidden = false;          // the wall blocks the goal's lines of sight to the endpoint
  double progress_m = 0;        // |self - endpoint| - |goal - endpoint|
};

struct CoverChoiceOptions {
  double offset_m = 0.6;  // goal distance from the wall line
  double inset_m = 0.5;   // goal distance inside the near end
  double min_progress_m = 1.0;
  double max_bound_m = 6.0;
  double hidden_bonus_m = 1.0;
  double min_bound_m = 0.8;          // closer than this is the wall the robot is already at
  double companion_keepout_m = 1.5;  // plus 10 % of the teammate's range to the endpoint
  double hide_half_width_m = 0.3;    // lines of sight this far either side must be blocked too
  // The straight path to the goal keeps this far from every seen wall, the chosen one included
  // (it must not clip a wall end on the way): the robot's radius + 0.1 m.
  double path_clearance_m = 0.5;
  // A team segment is confirmed (may be a goal) when two robots saw it, or one saw it from no
  // farther than this: the range at which BoundForward already trusts one sighting to move its
  // goal (RefineCover). Farther, one pixel of floor range is > 0.17 m and the sender's drift
  // is not averaged out by a second view.
  double confirm_range_m = 4.0;
  // A team segment within this of both ends of a wall of the robot's own scan is that wall.
  double same_wall_m = 0.5;
  // The team's segments are in their senders' odometry frames, each off this robot's by the
  // two robots' drift (0.4-0.5 m measured over DDS on trio, where the fusion's sigma said
  // 0.02 m). Where the own scan and the team saw the same wall, the farther end of the team's
  // copy from the own wall's line is the frames' disagreement seen now; over this, no team
  // segment is a goal: a wall that much nearer than its copy puts the copy's goal (offset_m
  // from it) inside the robot's radius of the real wall. offset_m minus the robot's radius.
  double team_frame_tolerance_m = 0.2;
  static CoverChoiceOptions From(const BehaviorOptions& options);
};

// The goal beside `wall` on the side facing `self`; empty only for a degenerate wall.
std::optional<CoverGoal> GoalBeside(const WallSegment& wall, const Eigen::Vector2d& self,
                                    const Eigen::Vector2d& endpoint,
                                    const CoverChoiceOptions& options);

std::optional<CoverGoal> ChooseCover(const std::vector<WallSegment>& walls,
                                     const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                                     const std::vector<Eigen::Vector2d>& teammates,
                                     const CoverChoiceOptions& options,
                                     CoverChoiceTrace* trace = nullptr);

// The team's fused cover segments (map frame, which is this robot's odometry frame up to drift)
// as walls for ChooseCover: near is the end nearer the endpoint. Segments seen by teammates
// count like the robot's own scan, so cover beyond its cameras' view can be chosen.
std::vector<WallSegment> TeamWalls(const std::vector<map::CoverSegment>& segments,
                                   const Eigen::Vector2d& endpoint);

// Seen by two robots, or by one from within options.confirm_range_m.
bool Confirmed(const map::CoverSegment& segment, const CoverChoiceOptions& options);

// Both ends of `a` lie within tolerance_m of segment `b`.
bool SameWall(const WallSegment& a, const WallSegment& b, double tolerance_m);

// How far the team's frame is seen to disagree with the own scan: over every team segment (of
// `team`: ChooseCoverWithTeam passes the confirmed ones) that
// is a wall of the own scan (SameWall, options.same_wall_m), the largest distance of its ends
// from that own wall's line. Empty when no wall was seen by both (no evidence either way).
std::optional<double> TeamFrameDisagreement(const std::vector<WallSegment>& own,
                                            const std::vector<WallSegment>& team,
                                            const CoverChoiceOptions& options);

// The choice with shared cover (issue 12 §2). The robot's own scan comes first: when
// ChooseCover finds a goal among `own`, that goal is the answer, exactly as without sharing.
// Only when it finds none may a team segment be the goal, and only a Confirmed one that is not
// a wall of the own scan (that wall was just rejected, from a better view), and only while the
// team's copies of the own scan's walls lie within team_frame_tolerance_m of them
// (TeamFrameDisagreement: the senders' drift, which no sigma carries, seen where it can be). Every team segment,
// confirmed or not, then counts as a wall the path must keep clear of. Why: a far, single view
// has a biased range and carries the sender's odometry drift, while the own scan is in the
// robot's own frame and RefineCover corrects it on the way; and a duplicate of an own wall,
// offset by that bias, must neither replace it nor block its goal.
std::optional<CoverGoal> ChooseCoverWithTeam(const std::vector<WallSegment>& own,
                                             const std::vector<map::CoverSegment>& team,
                                             const Eigen::Vector2d& self,
                                             const Eigen::Vector2d& endpoint,
                                             const std::vector<Eigen::Vector2d>& teammates,
                                             const CoverChoiceOptions& options,
                                             CoverChoiceTrace* trace = nullptr);

// With a trace (cover_choice_trace.hpp), both choices write every wall they weighed into it
// (reset first): the own scan's walls, then the team's segments, each with its verdict.

// True when segments [a0, a1] and [b0, b1] cross.
bool SegmentsCross(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1);

}  // namespace overwatch::behavior
