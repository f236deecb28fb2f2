#include "overwatch/mission/arena_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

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

void DrawChange(cv::Mat& img, cv::Point at, State to) {
  const int radius = to == State::kWatch ? 8 : 4;
  cv::circle(img, at, radius, StateColor(to), cv::FILLED, cv::LINE_AA);
  cv::circle(img, at, radius, kText, 1, cv::LINE_AA);
}

// Pale per-robot underlay, so that two tracks in the same state stay apart.
cv::Scalar RobotHalo(std::size_t index) {
  static const cv::Scalar kHalos[] = {{255, 196, 128}, {200, 170, 255}, {150, 225, 225},
                                      {230, 230, 140}};
  return kHalos[index % (sizeof kHalos / sizeof kHalos[0])];
}

void DrawTrack(cv::Mat& img, const MapFrame& f, const RobotTrack& track, std::size_t index) {
  const auto& pts = track.points;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    cv::line(img, f.Px(pts[i - 1].pose.position()), f.Px(pts[i].pose.position()),
             RobotHalo(index), 7, cv::LINE_AA);
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    cv::line(img, f.Px(pts[i - 1].pose.position()), f.Px(pts[i].pose.position()),
             StateColor(pts[i].state), 2, cv::LINE_AA);
  }
  // A stationary state (WATCH) has no length: mark every state change where it happened,
  // WATCH first so that the smaller marks drawn after it stay visible inside it.
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].state != State::kWatch || pts[i - 1].state == State::kWatch) continue;
    DrawChange(img, f.Px(pts[i].pose.position()), State::kWatch);
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].state == pts[i - 1].state || pts[i].state == State::kWatch) continue;
    DrawChange(img, f.Px(pts[i].pose.position()), pts[i].state);
  }
  if (pts.empty()) return;
  const cv::Point start = f.Px(pts.front().pose.position());
  const cv::Point end = f.Px(pts.back().pose.position());
  cv::circle(img, start, 7, kText, 1, cv::LINE_AA);
  Label(img, track.name, start + cv::Point(9, -6), kText);
  cv::circle(img, end, 6, StateColor(pts.back().state), cv::FILLED, cv::LINE_AA);
  Label(img, track.name, end + cv::Point(8, 14), kText);
}

void DrawLegend(cv::Mat& img, const sim::Arena& arena, const std::vector<RobotTrack>& tracks,
                int x0) {
  const std::vector<std::pair<std::string, cv::Scalar>> lines = {
      {"track: START", StateColor(State::kStart)},
      {"track: BOUND FORWARD", StateColor(State::kBoundForward)},
      {"track: WATCH", StateColor(State::kWatch)},
      {"track: END", StateColor(State::kEnd)},
      {"cover (yellow wall)", kCover},
      {"wall / obstacle", kObstacle},
      {"beacon, endpoint radius", kRed},
      {"intruder path", kIntruder},
  };
  Label(img, "arena: " + arena.name, {x0, 30}, kText);
  int y = 60;
  for (const auto& [text, color] : lines) {
    cv::line(img, {x0, y - 4}, {x0 + 24, y - 4}, color, 4);
    Label(img, text, {x0 + 32, y}, kText);
    y += 22;
  }
  Label(img, "ring: start, dot: end of track", {x0, y + 8}, kText);
  Label(img, "outlined dot: state change", {x0, y + 30}, kText);
  Label(img, "x: collision", {x0, y + 52}, kText);
  y += 84;
  for (std::size_t i = 0; i < tracks.size(); ++i, y += 22) {
    cv::line(img, {x0, y - 4}, {x0 + 24, y - 4}, RobotHalo(i), 7);
    Label(img, "robot " + tracks[i].name, {x0 + 32, y}, kText);
  }
}

}  // namespace

cv::Scalar StateColor(State state) {
  switch (state) {
    case State::kStart: return {150, 150, 150};
    case State::kBoundForward: return {0, 150, 60};
    case State::kWatch: return {40, 110, 230};
    case State::kEnd: return {200, 20, 20};
  }
  return {0, 0, 0};
}

cv::Mat RenderArenaMap(const sim::Arena& arena, const std::vector<RobotTrack>& tracks,
                       const std::vector<Collision>& collisions, const ArenaMapOptions& options) {
  const double longest_m = std::max({arena.size.x(), arena.size.y(), 1e-3});
  const MapFrame f{options.longest_side_px / longest_m, options.margin_px, arena.size.y()};
  const int room_w = f.Len(arena.size.x()) + 2 * f.margin_px;
  const int room_h = f.Len(arena.size.y()) + 2 * f.margin_px;
  cv::Mat img(std::max(room_h, 280), room_w + options.legend_width_px, CV_8UC3,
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
