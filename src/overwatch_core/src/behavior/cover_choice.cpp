#include "overwatch/core/behavior/cover_choice.hpp"

#include <algorithm>
#include <cmath>

namespace overwatch::behavior {
namespace {

constexpr double kStepM = 0.25;  // goal positions tried along the wall

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Hidden: the sight lines from the goal and from either side of it to the endpoint all meet
// the wall.
bool Hidden(const Eigen::Vector2d& goal, const WallSegment& wall, const Eigen::Vector2d& endpoint,
            double half_width_m) {
  const Eigen::Vector2d sight = (endpoint - goal).normalized();
  const Eigen::Vector2d across(-sight.y(), sight.x());
  for (double k : {-1.0, 0.0, 1.0}) {
    const Eigen::Vector2d from = goal + k * half_width_m * across;
    if (!SegmentsCross(from, endpoint, wall.near, wall.far)) return false;
  }
  return true;
}

CoverGoal MakeGoal(const WallSegment& wall, const Eigen::Vector2d& goal,
                   const Eigen::Vector2d& toward_self, const Eigen::Vector2d& self,
                   const Eigen::Vector2d& endpoint) {
  CoverGoal out;
  out.wall = wall;
  out.goal = goal;
  const Eigen::Vector2d face = (wall.near - wall.far).normalized();
  out.face_heading_rad = std::atan2(face.y(), face.x());
  // The wall lies on the far side of the goal (opposite toward_self).
  out.wall_on_left = Cross(face, -toward_self) > 0;
  out.progress_m = (self - endpoint).norm() - (goal - endpoint).norm();
  return out;
}

double PointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// The first wall of `walls` the path from -> to crosses or passes closer than clearance_m to.
std::optional<std::size_t> PathBlocker(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                       const std::vector<WallSegment>& walls, double clearance_m) {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const WallSegment& wall = walls[i];
    if (SegmentsCross(from, to, wall.near, wall.far)) return i;
    const double gap = std::min({PointToSegment(wall.near, from, to), PointToSegment(wall.far, from, to),
                                 PointToSegment(to, wall.near, wall.far)});
    if (gap < clearance_m) return i;
  }
  return std::nullopt;
}

// Walls with the indices they have in a trace (CoverChoiceTrace::walls).
struct Indexed {
  std::vector<WallSegment> walls;
  std::vector<std::size_t> ids;
  void Add(const WallSegment& wall, std::size_t id) {
    walls.push_back(wall);
    ids.push_back(id);
  }
};

Indexed Numbered(const std::vector<WallSegment>& walls, std::size_t first_id) {
  Indexed out;
  for (std::size_t i = 0; i < walls.size(); ++i) out.Add(walls[i], first_id + i);
  return out;
}

// The best goal beside one of `candidates`; a path must keep clear of every wall in `obstacles`.
// With a trace, each candidate's verdict is written to trace->walls[its id].
std::optional<CoverGoal> ChooseAmong(const Indexed& candidates, const Indexed& obstacles,
                                     const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                                     const std::vector<Eigen::Vector2d>& teammates,
                                     const CoverChoiceOptions& options, CoverChoiceTrace* trace) {
  std::optional<CoverGoal> best;
  std::optional<std::size_t> best_id;
  for (std::size_t k = 0; k < candidates.walls.size(); ++k) {
    TracedWall* traced = trace ? &trace->walls[candidates.ids[k]] : nullptr;
    const auto reject = [&](CoverVerdict verdict) {
      if (traced) traced->verdict = verdict;
    };
    const std::optional<CoverGoal> goal = GoalBeside(candidates.walls[k], self, endpoint, options);
    if (!goal) {
      reject(CoverVerdict::kDegenerate);
      continue;
    }
    const double bound = (goal->goal - self).norm();
    if (traced) {
      traced->goal = goal->goal;
      traced->progress_m = goal->progress_m;
      traced->bound_m = bound;
    }
    if (goal->progress_m < options.min_progress_m) {
      reject(CoverVerdict::kLittleProgress);
      continue;
    }
    if (bound < options.min_bound_m) {
      reject(CoverVerdict::kTooShort);
      continue;
    }
    if (bound > options.max_bound_m) {
      reject(CoverVerdict::kTooLong);
      continue;
    }
    if (const auto blocker = PathBlocker(self, goal->goal, obstacles.walls, options.path_clearance_m)) {
      reject(CoverVerdict::kPathBlocked);
      if (traced) traced->blocked_by = obstacles.ids[*blocker];
      continue;
    }
    const auto crowded = [&](const Eigen::Vector2d& mate) {
      return (goal->goal - mate).norm() <
             options.companion_keepout_m + 0.1 * (mate - endpoint).norm();
    };
    if (std::any_of(teammates.begin(), teammates.end(), crowded)) {
      reject(CoverVerdict::kCrowded);
      continue;
    }
    const auto score = [&](const CoverGoal& g) {
      return g.progress_m + (g.hidden ? options.hidden_bonus_m : 0.0);
    };
    reject(CoverVerdict::kOutscored);
    if (!best || score(*goal) > score(*best)) {
      best = goal;
      best_id = candidates.ids[k];
    }
  }
  if (trace && best_id) {
    trace->walls[*best_id].verdict = CoverVerdict::kChosen;
    trace->chosen = best_id;
    trace->goal = best->goal;
  }
  return best;
}

void StartTrace(const std::vector<WallSegment>& own, const Eigen::Vector2d& self,
                const Eigen::Vector2d& endpoint, const std::vector<Eigen::Vector2d>& teammates,
                CoverChoiceTrace* trace) {
  if (!trace) return;
  *trace = CoverChoiceTrace{};
  trace->self = self;
  trace->endpoint = endpoint;
  trace->teammates = teammates;
  for (const WallSegment& wall : own) {
    TracedWall t;
    t.source = CoverSource::kOwn;
    t.near = wall.near;
    t.far = wall.far;
    trace->walls.push_back(t);
  }
}

}  // namespace

CoverChoiceOptions CoverChoiceOptions::From(const BehaviorOptions& options) {
  CoverChoiceOptions out;
  out.offset_m = options.cover_offset_m;
  out.inset_m = options.cover_inset_m;
  out.min_progress_m = options.min_progress_m;
  out.max_bound_m = options.max_bound_m;
  out.path_clearance_m = options.robot.base.radius_m + 0.1;
  out.team_frame_tolerance_m = std::max(0.0, out.offset_m - options.robot.base.radius_m);
  return out;
}

bool SegmentsCross(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1) {
  const Eigen::Vector2d r = a1 - a0;
  const Eigen::Vector2d s = b1 - b0;
  const double denom = Cross(r, s);
  if (std::abs(denom) < 1e-12) return false;
  const double t = Cross(b0 - a0, s) / denom;
  const double u = Cross(b0 - a0, r) / denom;
  return t >= 0 && t <= 1 && u >= 0 && u <= 1;
}

std::optional<CoverGoal> GoalBeside(const WallSegment& wall, const Eigen::Vector2d& self,
                                    const Eigen::Vector2d& endpoint,
                                    const CoverChoiceOptions& options) {
  const double length = (wall.far - wall.near).norm();
  if (length < 1e-3) return std::nullopt;
  const Eigen::Vector2d along = (wall.far - wall.near) / length;
  Eigen::Vector2d normal(-along.y(), along.x());
  if (normal.dot(self - wall.near) < 0) normal = -normal;  // toward the robot's side
  const double first = std::min(options.inset_m, 0.5 * length);
  const auto spot = [&](double t) {
    return Eigen::Vector2d(wall.near + t * along + options.offset_m * normal);
  };
  if (normal.dot(endpoint - wall.near) < 0) {  // the endpoint is beyond the wall: look for a hide
    for (double t = first; t <= length - first + 1e-9; t += kStepM) {
      if (Hidden(spot(t), wall, endpoint, options.hide_half_width_m)) {
        CoverGoal goal = MakeGoal(wall, spot(t), normal, self, endpoint);
        goal.hidden = true;
        return goal;
      }
    }
  }
  return MakeGoal(wall, spot(first), normal, self, endpoint);
}

std::optional<CoverGoal> ChooseCover(const std::vector<WallSegment>& walls,
                                     const Eigen::Vector2d& self, const Eigen::Vector2d& endpoint,
                                     const std::vector<Eigen::Vector2d>& teammates,
                                     const CoverChoiceOptions& options, CoverChoiceTrace* trace) {
  StartTrace(walls, self, endpoint, teammates, trace);
  const Indexed own = Numbered(walls, 0);
  return ChooseAmong(own, own, self, endpoint, teammates, options, trace);
}

std::vector<WallSegment> TeamWalls(const std::vector<map::CoverSegment>& segments,
                                   const Eigen::Vector2d& endpoint) {
  std::vector<WallSegment> walls;
  for (const map::CoverSegment& s : segments) {
    const bool a_nearer = (s.a - endpoint).norm() <= (s.b - endpoint).norm();
    walls.push_back(a_nearer ? WallSegment{s.a, s.b} : WallSegment{s.b, s.a});
  }
  return walls;
}


bool Confirmed(const map::CoverSegment& segment, const CoverChoiceOptions& options) {
  return segment.robots.size() >= 2 || segment.nearest_range_m <= options.confirm_range_m;
}

bool SameWall(const WallSegment& a, const WallSegment& b, double tolerance_m) {
  return PointToSegment(a.near, b.near, b.far) < tolerance_m &&
         PointToSegment(a.far, b.near, b.far) < tolerance_m;
}

std::optional<double> TeamFrameDisagreement(const std::vector<WallSegment>& own,
                                            const std::vector<WallSegment>& team,
                                            const CoverChoiceOptions& options) {
  std::optional<double> worst;
  for (const WallSegment& copy : team) {
    // A copy is judged by the own wall that explains it best (the scan may hold one wall twice).
    std::optional<double> best;
    for (const WallSegment& mine : own) {
      const double length = (mine.far - mine.near).norm();
      const bool same = SameWall(mine, copy, options.same_wall_m) ||
                        SameWall(copy, mine, options.same_wall_m);
      if (!same || length < 1e-3) continue;
      const Eigen::Vector2d along = (mine.far - mine.near) / length;
      const Eigen::Vector2d normal(-along.y(), along.x());
      const double off = std::max(std::abs(normal.dot(copy.near - mine.near)),
                                  std::abs(normal.dot(copy.far - mine.near)));
      best = std::min(best.value_or(off), off);
    }
    if (best) worst = std::max(worst.value_or(*best), *best);
  }
  return worst;
}

std::optional<CoverGoal> ChooseCoverWithTeam(const std::vector<WallSegment>& own,
                                             const std::vector<map::CoverSegment>& team,
                                             const Eigen::Vector2d& self,
                                             const Eigen::Vector2d& endpoint,
                                             const std::vector<Eigen::Vector2d>& teammates,
                                             const CoverChoiceOptions& options,
                                             CoverChoiceTrace* trace) {
  std::optional<CoverGoal> mine = ChooseCover(own, self, endpoint, teammates, options, trace);
  const std::vector<WallSegment> team_walls = TeamWalls(team, endpoint);
  if (trace) {
    for (std::size_t i = 0; i < team.size(); ++i) {
      TracedWall t;
      t.source = CoverSource::kTeam;
      t.near = team_walls[i].near;
      t.far = team_walls[i].far;
      t.robots = team[i].robots.size();
      t.nearest_range_m = team[i].nearest_range_m;
      t.sigma_m = team[i].sigma_m;
      t.confirmed = Confirmed(team[i], options);
      trace->walls.push_back(t);
    }
  }
  if (mine) return mine;
  const auto verdict = [&](std::size_t i, CoverVerdict v) {
    if (trace) trace->walls[own.size() + i].verdict = v;
  };
  // Judged on confirmed segments only: a single far view's range error is not the frames'.
  std::vector<WallSegment> confirmed;
  for (std::size_t i = 0; i < team.size(); ++i) {
    if (Confirmed(team[i], options)) confirmed.push_back(team_walls[i]);
  }
  const std::optional<double> disagreement = TeamFrameDisagreement(own, confirmed, options);
  const bool frames_agree = !disagreement || *disagreement <= options.team_frame_tolerance_m;
  if (trace) trace->team_frame_disagreement_m = disagreement;
  Indexed candidates;
  Indexed obstacles = Numbered(own, 0);
  for (std::size_t i = 0; i < team.size(); ++i) {
    const WallSegment& wall = team_walls[i];
    obstacles.Add(wall, own.size() + i);
    if (!Confirmed(team[i], options)) {
      verdict(i, CoverVerdict::kUnconfirmed);
      continue;
    }
    const auto seen = [&](const WallSegment& mine) {
      return SameWall(mine, wall, options.same_wall_m) || SameWall(wall, mine, options.same_wall_m);
    };
    if (std::any_of(own.begin(), own.end(), seen)) {
      verdict(i, CoverVerdict::kSameAsOwn);
      continue;
    }
    if (!frames_agree) {
      verdict(i, CoverVerdict::kFrameMismatch);
      continue;
    }
    candidates.Add(wall, own.size() + i);
  }
  return ChooseAmong(candidates, obstacles, self, endpoint, teammates, options, trace);
}

}  // namespace overwatch::behavior
