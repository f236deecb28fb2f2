#include "overwatch/arena/arena_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "layout.hpp"
#include "overwatch/arena/corridor_check.hpp"

namespace overwatch::arena {
namespace {

using detail::Clearance;
using detail::Draw;
using detail::Layout;
using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxAttempts = 200;
constexpr int kMaxCover = 8;
constexpr double kMaxCoverGapM = 5.0;  // medium: along the line of advance

std::uint64_t Mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Where robot k >= 2 of a team starts: a second rank 1.4 m ahead of the first two, at the
// start's centre and 1.5 m either side. No draws, so that the pair's arenas (robots = 2) are
// the same whatever the team size code.
constexpr double kRankAheadM = 1.4;
constexpr double kRankSpacingM = 1.5;
constexpr const char* kExtraNames[] = {"r6", "r7", "r8"};

Vector2d ExtraStart(const Vector2d& start, int k) {
  const double lateral = k == 0 ? 0.0 : (k == 1 ? -kRankSpacingM : kRankSpacingM);
  return start + Vector2d(kRankAheadM, lateral);
}

// The room, the beacon on the east wall and the robots near the west wall facing it: r4 and r5
// side by side, and up to three more (r6, r7, r8) in a second rank (ExtraStart).
Layout Room(Draw& draw, Difficulty d, int robots) {
  Layout l;
  const double max_x = d == Difficulty::kEasy ? 14.0 : 25.0;
  const double min_x = d == Difficulty::kEasy ? 6.0 : 8.0;
  const double max_y = d == Difficulty::kHard ? 10.0 : (d == Difficulty::kEasy ? 12.0 : 16.0);
  l.arena.size = {draw.Uniform(min_x, max_x), draw.Uniform(6.0, max_y)};
  l.arena.endpoint.at = {l.arena.size.x() - 0.05, draw.Uniform(1.2, l.arena.size.y() - 1.2)};
  l.arena.endpoint.facing_rad = kPi;
  const double x = draw.Uniform(1.3, 1.7);
  const double yc = draw.Uniform(2.1, l.arena.size.y() - 2.1);
  l.start = {x, yc};
  const double toward = std::atan2(l.Beacon().y() - yc, l.Beacon().x() - x);
  for (const auto& [name, dy] : {std::pair{"r4", -0.8}, std::pair{"r5", 0.8}}) {
    l.arena.robots.push_back({name, {x, yc + dy, toward + draw.Uniform(-0.3, 0.3)}});
  }
  for (int k = 0; k + 2 < robots; ++k) {
    const Vector2d p = ExtraStart(l.start, k);
    const double yaw = std::atan2(l.Beacon().y() - p.y(), l.Beacon().x() - p.x());
    l.arena.robots.push_back({kExtraNames[k], {p.x(), p.y(), yaw}});
  }
  return l;
}

// Tries up to `tries` draws of one segment around the point `along` metres down the line of
// advance; angle_rad empty: any orientation. Returns whether one was placed.
bool PlaceNearLine(Draw& draw, Layout& l, std::vector<sim::Segment>& into, double along,
                   double lateral_max, std::optional<double> angle_rad, double len_lo,
                   double len_hi, int tries = 40) {
  for (int i = 0; i < tries; ++i) {
    const Vector2d c = l.start + along * l.Along() +
                       draw.Sign() * draw.Uniform(0.7, lateral_max) * l.Across();
    const double angle = angle_rad ? *angle_rad + draw.Uniform(-0.25, 0.25) : draw.Uniform(0, kPi);
    const sim::Segment s = detail::Centred(c, draw.Uniform(len_lo, len_hi), angle);
    if (detail::Clear(l, s, Clearance{})) {
      into.push_back(s);
      return true;
    }
  }
  return false;
}

// Short grey segments anywhere in the room.
void Clutter(Draw& draw, Layout& l, int count, double len_lo, double len_hi) {
  for (int k = 0; k < count; ++k) {
    for (int i = 0; i < 40; ++i) {
      const Vector2d c(draw.Uniform(1.0, l.arena.size.x() - 1.0), draw.Uniform(1.0, l.arena.size.y() - 1.0));
      const sim::Segment s = detail::Centred(c, draw.Uniform(len_lo, len_hi), draw.Uniform(0, kPi));
      if (detail::Clear(l, s, Clearance{})) {
        l.arena.obstacles.push_back(s);
        break;
      }
    }
  }
}

// Medium: a cover every <= 5 m along the line of advance, from the start to the beacon.
bool CoverEveryFewMetres(Draw& draw, Layout& l) {
  const double length = l.Length();
  double along = draw.Uniform(2.2, 4.0);
  double last = 0.0;
  while (along < length - 2.5) {
    if (static_cast<int>(l.arena.cover.size()) == kMaxCover) return false;
    if (!PlaceNearLine(draw, l, l.arena.cover, along, 2.0, std::nullopt, 0.8, 2.0)) return false;
    last = along;
    along += draw.Uniform(2.2, kMaxCoverGapM - 0.5);
  }
  // The last bound goes from the last cover to the beacon's neighbourhood (END, 1 m short).
  return length - last <= kMaxCoverGapM + 1.0;
}

// Hard: one or two partitions across the room, each with a door 1.4-2 m wide.
void Partitions(Draw& draw, Layout& l) {
  const int n = draw.Int(1, 2);
  const double w = l.arena.size.y();
  for (int k = 0; k < n; ++k) {
    const double x = l.arena.size.x() * (n == 1 ? draw.Uniform(0.35, 0.65)
                                                : (k == 0 ? draw.Uniform(0.28, 0.42)
                                                          : draw.Uniform(0.6, 0.72)));
    const double door = draw.Uniform(1.4, 2.0);
    const double y0 = draw.Uniform(0.8, w - 0.8 - door);
    if (y0 > 0.05) l.arena.obstacles.push_back({{x, 0.0}, {x, y0}});
    if (w - (y0 + door) > 0.05) l.arena.obstacles.push_back({{x, y0 + door}, {x, w}});
  }
}

// An intruder walking across the line of advance, somewhere in its middle part.
void Intruder(Draw& draw, Layout& l) {
  const double along = l.Length() * draw.Uniform(0.35, 0.9);
  const Vector2d c = l.start + along * l.Along();
  const double x = std::clamp(c.x(), 0.5, l.arena.size.x() - 0.5);
  sim::Intruder in;
  in.path = {{x, 0.5}, {x, l.arena.size.y() - 0.5}};
  if (draw.Int(0, 1) == 1) std::swap(in.path[0], in.path[1]);
  in.speed_mps = draw.Uniform(0.2, 0.4);
  in.start_s = draw.Uniform(0.0, 60.0);
  l.arena.intruders.push_back(in);
}

Layout Canonical(Draw& draw, Difficulty d, int robots, bool& ok) {
  Layout l = Room(draw, d, robots);
  ok = true;
  const double length = l.Length();
  switch (d) {
    case Difficulty::kEasy:
      for (int k = draw.Int(0, 3); k > 0; --k) {
        PlaceNearLine(draw, l, l.arena.cover, draw.Uniform(2.0, std::max(2.0, length - 2.5)), 2.5,
                      std::nullopt, 0.8, 2.0);
      }
      Clutter(draw, l, draw.Int(0, 1), 0.4, 1.2);
      break;
    case Difficulty::kMedium:
      ok = CoverEveryFewMetres(draw, l);
      Clutter(draw, l, draw.Int(1, 3), 0.4, 1.5);
      Intruder(draw, l);
      break;
    case Difficulty::kHard: {
      Partitions(draw, l);
      const double across = std::atan2(l.Along().y(), l.Along().x()) + kPi / 2;
      for (int k = draw.Int(3, kMaxCover); k > 0; --k) {
        PlaceNearLine(draw, l, l.arena.cover, draw.Uniform(2.0, std::max(2.0, length - 2.5)), 2.0,
                      draw.Int(0, 3) == 0 ? std::nullopt : std::optional<double>(across), 0.8, 2.5);
      }
      Clutter(draw, l, draw.Int(3, 6), 0.3, 0.8);
      Intruder(draw, l);
      Intruder(draw, l);
      break;
    }
  }
  return l;
}

// Quarter turns of the canonical layout, so that the beacon can be on any wall.
struct Turn {
  int quarter;
  Vector2d size;  // canonical
  Vector2d Point(const Vector2d& p) const {
    switch (quarter) {
      case 1: return {size.y() - p.y(), p.x()};
      case 2: return {size.x() - p.x(), size.y() - p.y()};
      case 3: return {p.y(), size.x() - p.x()};
      default: return p;
    }
  }
  Vector2d Size() const { return quarter % 2 == 0 ? size : Vector2d(size.y(), size.x()); }
  double Angle(double rad) const { return std::remainder(rad + quarter * kPi / 2, 2 * kPi); }
};

sim::Arena Turned(const sim::Arena& a, const Turn& t) {
  sim::Arena out = a;
  out.size = t.Size();
  out.endpoint.at = t.Point(a.endpoint.at);
  out.endpoint.facing_rad = t.Angle(a.endpoint.facing_rad);
  for (auto* list : {&out.cover, &out.obstacles}) {
    for (auto& s : *list) s = {t.Point(s.a), t.Point(s.b)};
  }
  for (auto& r : out.robots) {
    const Vector2d p = t.Point(r.pose.position());
    r.pose = {p.x(), p.y(), t.Angle(r.pose.yaw_rad)};
  }
  for (auto& in : out.intruders) {
    for (auto& p : in.path) p = t.Point(p);
  }
  return out;
}

}  // namespace

std::string_view to_string(Difficulty d) {
  switch (d) {
    case Difficulty::kEasy: return "easy";
    case Difficulty::kMedium: return "medium";
    case Difficulty::kHard: return "hard";
  }
  return "?";
}

std::optional<Difficulty> ParseDifficulty(std::string_view text) {
  for (const Difficulty d : {Difficulty::kEasy, Difficulty::kMedium, Difficulty::kHard}) {
    if (text == to_string(d)) return d;
  }
  return std::nullopt;
}

GeneratedArena GenerateArena(std::uint64_t seed, int index, Difficulty difficulty, int robots) {
  if (robots < kMinRobots || robots > kMaxRobots) {
    throw std::invalid_argument("robots: " + std::to_string(robots) + ": must be " +
                                std::to_string(kMinRobots) + " to " + std::to_string(kMaxRobots));
  }
  char stem[96];
  std::snprintf(stem, sizeof stem, "%s_%llu_%03d", std::string(to_string(difficulty)).c_str(),
                static_cast<unsigned long long>(seed), index);
  const std::string name =
      std::string(stem) + (robots == kMinRobots ? "" : "_n" + std::to_string(robots));
  const std::uint64_t base = Mix(Mix(seed) ^ (static_cast<std::uint64_t>(index) << 8) ^
                                 static_cast<std::uint64_t>(difficulty));
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    Draw draw(Mix(base + static_cast<std::uint64_t>(attempt)));
    bool ok = false;
    Layout layout = Canonical(draw, difficulty, robots, ok);
    if (!ok) continue;
    layout.arena.name = name;
    const Turn turn{draw.Int(0, 3), layout.arena.size};
    GeneratedArena out{name, ToYaml(Turned(layout.arena, turn)), {}, attempt + 1};
    try {
      out.arena = sim::ParseArenaText(out.yaml, out.name + ".yaml");
    } catch (const sim::ArenaError&) {
      continue;
    }
    if (CorridorCheck(out.arena).solvable) return out;
  }
  throw std::runtime_error("overwatch arena: no valid, solvable layout for " + name);
}

std::vector<GeneratedArena> GenerateArenas(std::uint64_t seed, int count, Difficulty difficulty,
                                           int robots) {
  std::vector<GeneratedArena> out;
  out.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) out.push_back(GenerateArena(seed, i, difficulty, robots));
  return out;
}

}  // namespace overwatch::arena
