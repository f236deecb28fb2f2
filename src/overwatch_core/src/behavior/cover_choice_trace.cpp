#include "overwatch/core/behavior/cover_choice_trace.hpp"

#include <cmath>
#include <sstream>

namespace overwatch::behavior {
namespace {

// Metres to 1 mm; a non-finite number (never expected) as null, so the line stays JSON.
void Number(std::ostringstream& out, double v) {
  if (!std::isfinite(v)) {
    out << "null";
    return;
  }
  out << std::round(v * 1000.0) / 1000.0;
}

void Point(std::ostringstream& out, const Eigen::Vector2d& p) {
  out << '[';
  Number(out, p.x());
  out << ',';
  Number(out, p.y());
  out << ']';
}

void Wall(std::ostringstream& out, const TracedWall& w) {
  out << "{\"src\":\"" << to_string(w.source) << "\",\"near\":";
  Point(out, w.near);
  out << ",\"far\":";
  Point(out, w.far);
  if (w.source == CoverSource::kTeam) {
    out << ",\"robots\":" << w.robots << ",\"range\":";
    Number(out, w.nearest_range_m);
    out << ",\"sigma\":";
    Number(out, w.sigma_m);
    out << ",\"confirmed\":" << (w.confirmed ? "true" : "false");
  }
  out << ",\"verdict\":\"" << to_string(w.verdict) << '"';
  if (w.goal) {
    out << ",\"goal\":";
    Point(out, *w.goal);
    out << ",\"progress\":";
    Number(out, w.progress_m);
    out << ",\"bound\":";
    Number(out, w.bound_m);
  }
  if (w.blocked_by) out << ",\"blocked_by\":" << *w.blocked_by;
  out << '}';
}

}  // namespace

std::string_view to_string(CoverSource source) {
  switch (source) {
    case CoverSource::kOwn: return "own";
    case CoverSource::kTeam: return "team";
  }
  return "unknown";
}

std::string_view to_string(CoverVerdict verdict) {
  switch (verdict) {
    case CoverVerdict::kChosen: return "CHOSEN";
    case CoverVerdict::kNotConsidered: return "NOT_CONSIDERED";
    case CoverVerdict::kUnconfirmed: return "UNCONFIRMED";
    case CoverVerdict::kSameAsOwn: return "SAME_AS_OWN";
    case CoverVerdict::kFrameMismatch: return "FRAME_MISMATCH";
    case CoverVerdict::kDegenerate: return "DEGENERATE";
    case CoverVerdict::kLittleProgress: return "LITTLE_PROGRESS";
    case CoverVerdict::kTooShort: return "TOO_SHORT";
    case CoverVerdict::kTooLong: return "TOO_LONG";
    case CoverVerdict::kPathBlocked: return "PATH_BLOCKED";
    case CoverVerdict::kCrowded: return "CROWDED";
    case CoverVerdict::kOutscored: return "OUTSCORED";
  }
  return "UNKNOWN";
}

std::string ToJson(const CoverChoiceTrace& trace) {
  std::ostringstream out;
  out << "{\"self\":";
  Point(out, trace.self);
  out << ",\"endpoint\":";
  Point(out, trace.endpoint);
  out << ",\"teammates\":[";
  for (std::size_t i = 0; i < trace.teammates.size(); ++i) {
    if (i) out << ',';
    Point(out, trace.teammates[i]);
  }
  out << "],\"chosen\":";
  if (trace.chosen) {
    out << *trace.chosen << ",\"source\":\"" << to_string(trace.walls[*trace.chosen].source)
        << '"';
  } else {
    out << "null";
  }
  if (trace.goal) {
    out << ",\"goal\":";
    Point(out, *trace.goal);
  }
  if (trace.team_frame_disagreement_m) {
    out << ",\"team_frame_disagreement\":";
    Number(out, *trace.team_frame_disagreement_m);
  }
  out << ",\"walls\":[";
  for (std::size_t i = 0; i < trace.walls.size(); ++i) {
    if (i) out << ',';
    Wall(out, trace.walls[i]);
  }
  out << "]}";
  return out.str();
}

}  // namespace overwatch::behavior
