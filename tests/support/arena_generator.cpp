#include "arena_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "overwatch/mission/mission_metrics.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::testing {
namespace {

using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }
  int Int(int lo, int hi) { return lo + static_cast<int>(engine_() % (hi - lo + 1)); }

 private:
  std::mt19937_64 engine_;
};

double Round(double v) { return std::round(v * 100.0) / 100.0; }

// The layout in the canonical frame: beacon on the east wall, robots near the west wall.
struct Layout {
  Vector2d size;
  Vector2d beacon;
  std::vector<mission::Segment> cover;
  std::vector<mission::Segment> obstacles;
  std::vector<std::pair<Vector2d, double>> starts;  // position, heading
};

double DistanceSegments(const mission::Segment& s, const mission::Segment& t) {
  return std::min({mission::DistanceToSegment(s.a, t), mission::DistanceToSegment(s.b, t),
                   mission::DistanceToSegment(t.a, s), mission::DistanceToSegment(t.b, s)});
}

// A wall piece 0.8-1.5 m long, either orientation, clear of everything placed so far.
bool PlaceSegment(Draw& draw, Layout& layout, std::vector<mission::Segment>& into) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double length = draw.Uniform(0.8, 1.5);
    const bool along_x = draw.Int(0, 1) == 0;
    const Vector2d c(draw.Uniform(2.6, layout.size.x() - 2.2), draw.Uniform(1.3, layout.size.y() - 1.3));
    const Vector2d half = along_x ? Vector2d(length / 2, 0) : Vector2d(0, length / 2);
    const mission::Segment s{c - half, c + half};
    bool clear = s.a.x() > 1.0 && s.b.x() < layout.size.x() - 1.0 && s.a.y() > 1.0 &&
                 s.b.y() < layout.size.y() - 1.0 &&
                 mission::DistanceToSegment(layout.beacon, s) > 2.0;
    for (const auto& [p, heading] : layout.starts) clear = clear && mission::DistanceToSegment(p, s) > 1.5;
    for (const auto& other : layout.cover) clear = clear && DistanceSegments(s, other) > 1.2;
    for (const auto& other : layout.obstacles) clear = clear && DistanceSegments(s, other) > 1.2;
    if (clear) {
      into.push_back(mission::Segment{{Round(s.a.x()), Round(s.a.y())}, {Round(s.b.x()), Round(s.b.y())}});
      return true;
    }
  }
  return false;
}

Layout Canonical(Draw& draw) {
  Layout l;
  l.size = {Round(draw.Uniform(8.0, 15.0)), Round(draw.Uniform(5.0, 9.0))};
  l.beacon = {l.size.x() - 0.05, Round(draw.Uniform(1.5, l.size.y() - 1.5))};
  const double y0 = draw.Uniform(1.2, l.size.y() - 2.6);
  const double gap = draw.Uniform(1.0, 1.4);
  const double x = draw.Uniform(1.0, 1.6);
  for (const double y : {y0, y0 + gap}) {
    const double toward = std::atan2(l.beacon.y() - y, l.beacon.x() - x);
    l.starts.push_back({{Round(x), Round(y)}, toward + draw.Uniform(-0.35, 0.35)});
  }
  const int covers = draw.Int(0, 4);
  for (int i = 0; i < covers; ++i) PlaceSegment(draw, l, l.cover);
  const int obstacles = draw.Int(0, 2);
  for (int i = 0; i < obstacles; ++i) PlaceSegment(draw, l, l.obstacles);
  return l;
}

// Rotates the canonical layout by quarter turns, so the beacon can be on any wall.
struct Turn {
  int quarter;
  Vector2d size;  // canonical size
  Vector2d Point(const Vector2d& p) const {
    switch (quarter) {
      case 1: return {size.y() - p.y(), p.x()};
      case 2: return {size.x() - p.x(), size.y() - p.y()};
      case 3: return {p.y(), size.x() - p.x()};
      default: return p;
    }
  }
  Vector2d Size() const { return quarter % 2 == 0 ? size : Vector2d(size.y(), size.x()); }
  double Angle(double rad) const { return rad + quarter * kPi / 2; }
};

std::string Fmt(const char* format, double a, double b) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

std::string Pt(const Vector2d& p) { return Fmt("[%.2f, %.2f]", p.x(), p.y()); }

std::string Segments(const std::vector<mission::Segment>& segments, const Turn& t) {
  if (segments.empty()) return " []\n";
  std::string out = "\n";
  for (const auto& s : segments) out += "  - [" + Pt(t.Point(s.a)) + ", " + Pt(t.Point(s.b)) + "]\n";
  return out;
}

std::string Yaml(const std::string& name, const Layout& l, const Turn& t) {
  const auto deg = [](double rad) { return std::remainder(rad, 2 * kPi) * 180.0 / kPi; };
  std::string y = "name: " + name + "\nsize: " + Pt(t.Size()) + "\nendpoint:\n  at: " +
                  Pt(t.Point(l.beacon)) + "\n" + Fmt("  facing_deg: %.1f\n", deg(t.Angle(kPi)), 0) +
                  "  width: 0.6\n  squares: 4\ncover:" + Segments(l.cover, t) +
                  "obstacles:" + Segments(l.obstacles, t) + "robots:\n";
  const char* names[] = {"r4", "r5"};
  for (std::size_t i = 0; i < l.starts.size(); ++i) {
    const Vector2d p = t.Point(l.starts[i].first);
    y += std::string("  ") + names[i] + ": [" + Fmt("%.2f, %.2f", p.x(), p.y()) +
         Fmt(", %.1f]\n", deg(t.Angle(l.starts[i].second)), 0);
  }
  return y;
}

}  // namespace

GeneratedArena RandomArena(std::uint64_t seed) {
  const std::string name = "generated_" + std::to_string(seed);
  for (std::uint64_t attempt = 0; attempt < 20; ++attempt) {
    Draw draw(seed * 7919 + attempt);
    const Layout layout = Canonical(draw);
    const Turn turn{draw.Int(0, 3), layout.size};
    GeneratedArena arena{name, Yaml(name, layout, turn)};
    try {
      sim::ParseArenaText(arena.yaml, name + ".yaml");
      return arena;
    } catch (const sim::ArenaError&) {
      // try the next layout of this seed
    }
  }
  throw std::runtime_error("RandomArena: no valid layout for seed " + std::to_string(seed));
}

}  // namespace overwatch::testing
