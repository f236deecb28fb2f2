#include "overwatch/mission/arena_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "overwatch/core/map/map_snapshot.hpp"

namespace overwatch::mission {
namespace {

using behavior::State;

const cv::Scalar kFloor(246, 244, 238);
const cv::Scalar kWall(120, 120, 120);
const cv::Scalar kObstacle(90, 90, 90);
const cv::Scalar kCover(235, 195, 0);
const cv::Scalar kRed(210, 30, 30);
const cv::Scalar kBlue(30, 60, 220);
const cv::Scalar kIntruder(200, 0, 200);
const cv::Scalar kText(20, 20, 20);
constexpr int kLegendRowPx = 22;
constexpr int kLegendRobotsY = 300;  // baseline of the first robot row, below the key rows

// World (metres, y up) to image (pixels, y down).
struct MapFrame {
  double scale_px_per_m;
  int margin_px;
  double height_m;
  cv::Point Px(const Eigen::Vector2d& p) const {
    return {margin_px + static_cast<int>(std::lround(p.x() * scale_px_per_m)),
            margin_px + static_cast<int>(std::lround((height_m - p.y()) * scale_px_per_m))};
  }
  int Len(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * scale_px_per_m))); }
};

void DrawSegments(cv::Mat& img, const MapFrame& f, const std::vector<sim::Segment>& segments,
                  const cv::Scalar& color, int thickness) {
  for (const auto& s : segments) cv::line(img, f.Px(s.a), f.Px(s.b), color, thickness, cv::LINE_AA);
}

void DrawDashed(cv::Mat& img, const MapFrame& f, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b, const cv::Scalar& color) {
  const double length = (b - a).norm();
  const int dashes = std::max(1, static_cast<int>(length / 0.15));
  for (int i = 0; i < dashes; i += 2) {
    const Eigen::Vector2d p0 = a + (b - a) * (static_cast<double>(i) / dashes);
    const Eigen::Vector2d p1 = a + (b - a) * (std::min(i + 1, dashes) / static_cast<double>(dashes));
    cv::line(img, f.Px(p0), f.Px(p1), color, 2, cv::LINE_AA);
  }
}

// The beacon as a row of alternating red and blue squares along its wall, and the endpoint
// circle.
void DrawEndpoint(cv::Mat& img, const MapFrame& f, const sim::Endpoint& e, double radius_m) {
  const Eigen::Vector2d along(-std::sin(e.facing_rad), std::cos(e.facing_rad));
  const Eigen::Vector2d out(std::cos(e.facing_rad), std::sin(e.facing_rad));
  const int squares = std::max(1, e.squares);
  for (int i = 0; i < squares; ++i) {
    const double u0 = -0.5 + static_cast<double>(i) / squares;
    const double u1 = -0.5 + static_cast<double>(i + 1) / squares;
    cv::line(img, f.Px(e.at + along * (u0 * e.width_m) + out * 0.05),
             f.Px(e.at + along * (u1 * e.width_m) + out * 0.05), i % 2 == 0 ? kRed : kBlue, 6);
  }
  cv::circle(img, f.Px(e.at), f.Len(radius_m), kRed, 1, cv::LINE_AA);
}

void DrawIntruders(cv::Mat& img, const MapFrame& f, const std::vector<sim::Intruder>& intruders) {
  for (const auto& intruder : intruders) {
    for (std::size_t i = 1; i < intruder.path.size(); ++i) {
      DrawDashed(img, f, intruder.path[i - 1], intruder.path[i], kIntruder);
    }
    if (!intruder.path.empty()) {
      cv::circle(img, f.Px(intruder.path.front()), f.Len(intruder.radius_m), kIntruder, 2,
                 cv::LINE_AA);
    }
  }
}

void Label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& color) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1, cv::LINE_AA);
}

// Line width by state: the colour says who, the line says what. BOUND FORWARD thick and solid,
// START thin, END dashed (DrawTrack); WATCH has no length and is marked with a square.
int StateWidth(State state) { return state == State::kStart ? 1 : 3; }

void DrawWatchMark(cv::Mat& img, cv::Point at, const cv::Scalar& robot) {
  const cv::Rect square(at - cv::Point(6, 6), cv::Size(13, 13));
  cv::rectangle(img, square, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, square, robot, 3);
  cv::rectangle(img, square, kText, 1);
}

void DrawBoundMark(cv::Mat& img, cv::Point at, const cv::Scalar& robot) {
  cv::circle(img, at, 4, robot, cv::FILLED, cv::LINE_AA);
  cv::circle(img, at, 4, kText, 1, cv::LINE_AA);
}

cv::Scalar RobotColor(std::size_t index) {
  const cv::Vec3b c = map::TrackColour(index);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

void DrawTrack(cv::Mat& img, const MapFrame& f, const RobotTrack& track, std::size_t index) {
  const auto& pts = track.points;
  const cv::Scalar colour = RobotColor(index);
  double along_m = 0;  // distance driven so far: END is dashed by it, 0.15 m on, 0.15 m off
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2d a = pts[i - 1].pose.position();
    const Eigen::Vector2d b = pts[i].pose.position();
    along_m += (b - a).norm();
    const State state = pts[i].state;
    if (state == State::kEnd && static_cast<long>(along_m / 0.15) % 2 == 1) continue;
    cv::line(img, f.Px(a), f.Px(b), colour, StateWidth(state), cv::LINE_AA);
  }
  // Every change of state where it happened: a square where a WATCH began, a dot where a
  // BOUND FORWARD began (WATCH first, so that a dot drawn on the same spot stays visible).
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].state == State::kWatch && pts[i - 1].state != State::kWatch) {
      DrawWatchMark(img, f.Px(pts[i].pose.position()), colour);
    }
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].state == State::kBoundForward && pts[i - 1].state != State::kBoundForward) {
      DrawBoundMark(img, f.Px(pts[i].pose.position()), colour);
    }
  }
  if (pts.empty()) return;
  const cv::Point start = f.Px(pts.front().pose.position());
  const cv::Point end = f.Px(pts.back().pose.position());
  cv::circle(img, start, 7, colour, 2, cv::LINE_AA);
  Label(img, track.name, start + cv::Point(9, -6), kText);
  cv::circle(img, end, 6, colour, cv::FILLED, cv::LINE_AA);
  cv::circle(img, end, 6, kText, 1, cv::LINE_AA);
  Label(img, track.name, end + cv::Point(8, 14), kText);
}

void LegendLine(cv::Mat& img, int x0, int y, const cv::Scalar& color, int width, bool dashed) {
  for (int x = x0; x < x0 + 24; x += dashed ? 8 : 24) {
    cv::line(img, {x, y - 4}, {std::min(x0 + 24, x + (dashed ? 4 : 24)), y - 4}, color, width);
  }
}

void DrawLegend(cv::Mat& img, const sim::Arena& arena, const std::vector<RobotTrack>& tracks,
                int x0) {
  Label(img, "arena: " + arena.name, {x0, 30}, kText);
  int y = 60;
  const auto row = [&](const std::string& text) {
    Label(img, text, {x0 + 32, y}, kText);
    y += kLegendRowPx;
  };
  // The states, drawn in ink: every robot's track uses the same styles in its own colour.
  LegendLine(img, x0, y, kText, StateWidth(State::kStart), false);
  row("thin: START");
  LegendLine(img, x0, y, kText, StateWidth(State::kBoundForward), false);
  DrawBoundMark(img, {x0 + 4, y - 4}, cv::Scalar(255, 255, 255));
  row("thick, dot: BOUND FORWARD");
  DrawWatchMark(img, {x0 + 12, y - 4}, cv::Scalar(255, 255, 255));
  row("square: WATCH");
  LegendLine(img, x0, y, kText, StateWidth(State::kEnd), true);
  row("dashed: END");
  const std::vector<std::pair<std::string, cv::Scalar>> lines = {
      {"cover (yellow wall)", kCover},
      {"wall / obstacle", kObstacle},
      {"beacon, endpoint radius", kRed},
      {"intruder path", kIntruder},
  };
  for (const auto& [text, color] : lines) {
    cv::line(img, {x0, y - 4}, {x0 + 24, y - 4}, color, 4);
    row(text);
  }
  Label(img, "ring: start, dot: end of track", {x0, y + 8}, kText);
  Label(img, "x: collision", {x0, y + 30}, kText);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const int ry = kLegendRobotsY + static_cast<int>(i) * kLegendRowPx;
    cv::rectangle(img, cv::Rect(x0 + 4, ry - 12, 16, 14), RobotColor(i), cv::FILLED);
    cv::rectangle(img, cv::Rect(x0 + 4, ry - 12, 16, 14), kText, 1);
    Label(img, "robot " + tracks[i].name, {x0 + 32, ry}, kText);
  }
}

}  // namespace

namespace {

MapFrame FrameOf(const sim::Arena& arena, const ArenaMapOptions& options) {
  const double longest_m = std::max({arena.size.x(), arena.size.y(), 1e-3});
  return {options.longest_side_px / longest_m, options.margin_px, arena.size.y()};
}

int RoomWidthPx(const sim::Arena& arena, const MapFrame& f) {
  return f.Len(arena.size.x()) + 2 * f.margin_px;
}

}  // namespace

cv::Point LegendSwatch(const sim::Arena& arena, const ArenaMapOptions& options, std::size_t index) {
  const int x0 = RoomWidthPx(arena, FrameOf(arena, options)) + 8;
  return {x0 + 12, kLegendRobotsY + static_cast<int>(index) * kLegendRowPx - 5};
}

cv::Mat RenderArenaMap(const sim::Arena& arena, const std::vector<RobotTrack>& tracks,
                       const std::vector<Collision>& collisions, const ArenaMapOptions& options) {
  const MapFrame f = FrameOf(arena, options);
  const int room_w = RoomWidthPx(arena, f);
  const int room_h = f.Len(arena.size.y()) + 2 * f.margin_px;
  const int legend_h = kLegendRobotsY + static_cast<int>(tracks.size()) * kLegendRowPx;
  cv::Mat img(std::max(room_h, legend_h), room_w + options.legend_width_px, CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::rectangle(img, f.Px({0, arena.size.y()}), f.Px({arena.size.x(), 0}), kFloor, cv::FILLED);
  DrawSegments(img, f, arena.BorderWalls(), kWall, 4);
  DrawSegments(img, f, arena.obstacles, kObstacle, 3);
  DrawSegments(img, f, arena.cover, kCover, 5);
  DrawEndpoint(img, f, arena.endpoint, options.endpoint_radius_m);
  DrawIntruders(img, f, arena.intruders);
  for (std::size_t i = 0; i < tracks.size(); ++i) DrawTrack(img, f, tracks[i], i);
  for (const auto& c : collisions) {
    cv::drawMarker(img, f.Px(c.pose.position()), kText, cv::MARKER_TILTED_CROSS, 14, 2, cv::LINE_AA);
  }
  DrawLegend(img, arena, tracks, room_w + 8);
  return img;
}

}  // namespace overwatch::mission
