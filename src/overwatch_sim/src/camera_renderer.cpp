#include "camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "camera_renderer_columns.hpp"
#include "camera_renderer_pixels.hpp"
#include "camera_renderer_shade.hpp"
#include "camera_renderer_spans.hpp"
#include "geometry2d.hpp"

namespace overwatch::sim {
namespace {

using render_pixels::WriteRow;
using render_columns::ColumnRange;
using render_columns::ColumnsOfAngles;
using render_columns::WallColumns;

// Base colours (RGB, 0-255 before lighting). Neutral tones have low saturation by design.
const cv::Vec3f kWallGrey(150, 150, 150);
const cv::Vec3f kCoverYellow(235, 205, 40);
const cv::Vec3f kFloor(118, 110, 100);
const cv::Vec3f kCeiling(205, 205, 210);
constexpr double kFarM = 1e4;

cv::Vec3f WallColor(Material m) { return m == Material::kCover ? kCoverYellow : kWallGrey; }

}  // namespace

CameraRenderer::CameraRenderer(const Arena& arena, const CameraOptions& options,
                               std::uint64_t noise_seed)
    : options_(options),
      wall_height_m_(arena.wall_height_m),
      endpoint_(arena.endpoint),
      focal_px_(0.5 * options.width_px / std::tan(0.5 * options.hfov_rad)),
      cx_(0.5 * options.width_px),
      cy_(0.5 * options.height_px),
      column_model_{options.width_px, cx_, focal_px_, 0.5 * options.hfov_rad} {
  for (int x = 0; x < options_.width_px; ++x) {
    col_cos_.push_back(std::cos(ColumnAngle(x)));
    col_sin_.push_back(std::sin(ColumnAngle(x)));
  }
  for (int y = 0; y < options_.height_px; ++y) {
    const double below = (y + 0.5) - cy_;
    floor_depth_m_.push_back(
        below > 0 ? static_cast<float>(focal_px_ * options_.mount_height_m / below) : 0.0f);
  }
  for (const float depth : floor_depth_m_) floor_shade_.push_back(depth > 0 ? DistanceShade(depth) : 0);
  noise_offset_ = static_cast<int>(std::ceil(3.0 * options_.noise_sigma));
  if (noise_offset_ > 0) {
    cv::Mat noise(options_.height_px + kNoiseMargin, options_.width_px + kNoiseMargin, CV_32FC3);
    cv::RNG rng(noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, noise_offset_, options_.noise_sigma);
    noise.convertTo(noise_bank_, CV_8UC3);  // rounds and saturates
  }
}

double CameraRenderer::ColumnAngle(int x) const { return std::atan2(cx_ - (x + 0.5), focal_px_); }

cv::Mat CameraRenderer::RecycledFrame() const {
  for (const cv::Mat& frame : pool_) {
    if (frame.u != nullptr && frame.u->refcount == 1) return frame;
  }
  cv::Mat frame(options_.height_px, options_.width_px, CV_8UC3);
  if (pool_.size() < kPoolFrames) pool_.push_back(frame);
  return frame;
}

// Column x shows its wall's colour on rows [wall.y0, wall.y1] and the background elsewhere: its
// events extend the previous column's when that column's wall starts (ends) on the same row.
inline void CameraRenderer::AddWallEvents(int x, const ColumnHit& wall) const {
  auto& events = scratch_.events;
  int& start = scratch_.open_start;
  int& end = scratch_.open_end;
  render_spans::Event* const open_start = start >= 0 ? &events[static_cast<std::size_t>(start)]
                                                     : nullptr;
  if (open_start != nullptr && open_start->y == wall.y0 && open_start->x + open_start->n == x) {
    ++open_start->n;
  } else {
    start = static_cast<int>(events.size());
    events.push_back({wall.y0, x, 1, cv::Vec3b(), true, true});
  }
  if (wall.y1 + 1 >= options_.height_px) return;
  render_spans::Event* const open_end = end >= 0 ? &events[static_cast<std::size_t>(end)]
                                                 : nullptr;
  if (open_end != nullptr && open_end->y == wall.y1 + 1 && open_end->x + open_end->n == x) {
    ++open_end->n;
  } else {
    end = static_cast<int>(events.size());
    events.push_back({wall.y1 + 1, x, 1, cv::Vec3b(), false, true});
  }
}

void CameraRenderer::Render(const Scene& scene, const CameraView& view, cv::Mat& rgb) const {
  if (rgb.empty()) rgb = RecycledFrame();
  rgb.create(options_.height_px, options_.width_px, CV_8UC3);
  scratch_.columns.resize(static_cast<std::size_t>(options_.width_px));
  scratch_.wall_rgb.resize(3 * static_cast<std::size_t>(options_.width_px));
  const Eigen::Vector2d axis(std::cos(view.yaw_rad), std::sin(view.yaw_rad));
  scene.WallTermsFrom(view.position, scratch_.wall_terms);
  CullWalls(axis);
  FindCylinderColumns(scene, view, axis);
  CastColumns(scene, view, axis);
  // Every pixel is written once, with its colour (the last painted over it, far to near) plus
  // the noise bank's window at (dx, dy), saturating (what a final cv::add of the window would
  // give).
  scratch_.panel_columns = WallColumns(column_model_, axis, scene.panel().a - view.position,
                                       scene.panel().b - view.position);
  scratch_.events.clear();
  MarkOverlayColumns(scene, view);
  scratch_.panel_first_row.assign(static_cast<std::size_t>(endpoint_.squares) + 1, -1);
  for (int x = 0; x < options_.width_px; ++x) {
    const auto at = static_cast<std::size_t>(x);
    const ColumnHit& wall = scratch_.columns[at];
    if (scratch_.overlay[at] == 0) {  // the wall only (or nothing)
      if (wall.y0 <= wall.y1) AddWallEvents(x, wall);
      continue;
    }
    scratch_.spans.clear();
    if (wall.y0 <= wall.y1) {
      scratch_.spans.push_back(
          {wall.y0, wall.y1, cv::Vec3b(&scratch_.wall_rgb[3 * at])});
    }
    DrawOverlays(scene, view, x);
    if (wall.y0 <= wall.y1 && scratch_.spans.size() == 1) {
      AddWallEvents(x, wall);  // nothing over the wall
    } else {
      render_spans::ColumnEventsPainted(x, options_.height_px, scratch_.spans, scratch_.bounds,
                                        scratch_.events);
    }
  }
  scratch_.noise = nullptr;
  scratch_.noise_step = noise_bank_.step[0];
  if (!noise_bank_.empty()) {
    scratch_.noise = noise_bank_.ptr<std::uint8_t>(std::clamp(view.noise_dy, 0, kNoiseMargin - 1)) +
                     3 * static_cast<std::size_t>(std::clamp(view.noise_dx, 0, kNoiseMargin - 1));
  }
  FillRows(view.gain, rgb);
}

// scratch_.overlay[x] = 1 where the panel or a cylinder other than the own robot's can be in
// column x (their column ranges), else 0.
void CameraRenderer::MarkOverlayColumns(const Scene& scene, const CameraView& view) const {
  auto& overlay = scratch_.overlay;
  overlay.assign(static_cast<std::size_t>(options_.width_px), 0);
  scratch_.open_start = -1;
  scratch_.open_end = -1;
  const auto mark = [&](const ColumnRange& r) {
    for (int x = std::max(r.lo, 0); x <= std::min(r.hi, options_.width_px - 1); ++x) {
      overlay[static_cast<std::size_t>(x)] = 1;
    }
  };
  mark(scratch_.panel_columns);
  const auto& cylinders = scene.cylinders();
  for (std::size_t k = 0; k < cylinders.size(); ++k) {
    if (cylinders[k].robot >= 0 && cylinders[k].robot == view.robot) continue;
    mark(scratch_.cylinder_columns[k]);
  }
}

void CameraRenderer::CullWalls(const Eigen::Vector2d& axis) const {
  // Every column's ray is within hfov / 2 (< 90 deg) of the axis, so the rays cover a convex
  // wedge; a wall with both ends beyond one of its edges, or both behind the camera, is never
  // hit. The margin is far above the rounding of the rays and of the ends.
  constexpr double kMargin = 1e-6;
  const double h = 0.5 * options_.hfov_rad;
  const auto rotate = [&](double a) {
    return Eigen::Vector2d(axis.x() * std::cos(a) - axis.y() * std::sin(a),
                           axis.y() * std::cos(a) + axis.x() * std::sin(a));
  };
  const Eigen::Vector2d outward[3] = {rotate(h + 0.5 * geo::kPi), rotate(-h - 0.5 * geo::kPi),
                                      -axis};
  const auto beyond = [&](const Eigen::Vector2d& n, const Eigen::Vector2d& p) {
    return n.dot(p) > kMargin * p.norm();
  };
  auto& terms = scratch_.wall_terms;
  terms.erase(std::remove_if(terms.begin(), terms.end(),
                             [&](const WallRayTerms& w) {
                               const Eigen::Vector2d a = w.ao;  // ends relative to the camera
                               const Eigen::Vector2d b = w.ao + w.ab;
                               for (const Eigen::Vector2d& n : outward) {
                                 if (beyond(n, a) && beyond(n, b)) return true;
                               }
                               return false;
                             }),
              terms.end());
}

void CameraRenderer::FindCylinderColumns(const Scene& scene, const CameraView& view,
                                         const Eigen::Vector2d& axis) const {
  constexpr double kMarginRad = 1e-3;  // far more than the rounding of the rays' directions
  constexpr double kHalfPi = 0.5 * geo::kPi;
  const auto& cylinders = scene.cylinders();
  scratch_.cylinder_columns.assign(cylinders.size(), ColumnRange{0, options_.width_px - 1});
  for (std::size_t k = 0; k < cylinders.size(); ++k) {
    const Eigen::Vector2d oc = cylinders[k].center - view.position;
    const double d = oc.norm();
    ColumnRange& reach = scratch_.cylinder_columns[k];
    if (!(d > cylinders[k].radius_m)) continue;  // inside (never hit) or degenerate: test all
    // A ray hits the circle only within asin(r / d) of the direction to its centre.
    const double centre = std::atan2(axis.x() * oc.y() - axis.y() * oc.x(), axis.dot(oc));
    const double half = std::asin(cylinders[k].radius_m / d) + kMarginRad;
    if (std::abs(centre) - half >= kHalfPi) {  // behind: every ray is within +-hfov / 2 < 90 deg
      reach = {1, 0};
      continue;
    }
    reach = ColumnsOfAngles(column_model_, centre - half, centre + half);
  }
}

void CameraRenderer::CastColumns(const Scene& scene, const CameraView& view,
                                 const Eigen::Vector2d& axis) const {
  const int width = options_.width_px;
  const auto n = static_cast<std::size_t>(width);
  Scratch& s = scratch_;
  s.dirs.resize(n);
  s.wall_t.assign(n, kFarM);
  s.wall_index.assign(n, -1);
  for (std::size_t x = 0; x < n; ++x) {
    const double c = col_cos_[x];
    const double sn = col_sin_[x];
    s.dirs[x] = Eigen::Vector2d(axis.x() * c - axis.y() * sn, axis.y() * c + axis.x() * sn);
  }
  // Wall by wall (in the order of the terms, so ties go to the same wall as a per-column cast),
  // over the columns that can see it only.
  const SimdLevel level = BestSimdLevel();  // once per frame
  for (const WallRayTerms& w : s.wall_terms) {
    const ColumnRange r = WallColumns(column_model_, axis, w.ao, w.ao + w.ab);
    if (r.lo > r.hi) continue;
    const auto lo = static_cast<std::size_t>(r.lo);
    Scene::CastWallOver(w, &s.dirs[lo], r.hi - r.lo + 1, &s.wall_t[lo], &s.wall_index[lo],
                        level);
  }
  // Each column's wall rows and colour (render_shade: 4 columns per step where the CPU can).
  s.normal_x.resize(n);
  s.normal_y.resize(n);
  s.base_rgb.resize(3 * n);
  s.rows.resize(2 * n);
  for (std::size_t x = 0; x < n; ++x) {
    if (s.wall_index[x] < 0) {  // shaded too (kFarM away) but never shown
      s.normal_x[x] = s.normal_y[x] = 0;
      s.base_rgb[3 * x] = s.base_rgb[3 * x + 1] = s.base_rgb[3 * x + 2] = 0;
      continue;
    }
    const WallSegment& w = scene.walls()[static_cast<std::size_t>(s.wall_index[x])];
    s.normal_x[x] = w.normal.x();
    s.normal_y[x] = w.normal.y();
    const cv::Vec3f base = WallColor(w.material);
    for (std::size_t c = 0; c < 3; ++c) s.base_rgb[3 * x + c] = base[static_cast<int>(c)];
  }
  const render_shade::Lighting lighting{view.gain, options_.distance_shading_floor,
                                        options_.distance_shading_per_m,
                                        static_cast<double>(noise_offset_)};
  const render_shade::Pinhole pinhole{cy_, focal_px_, options_.mount_height_m,
                                      4.0 * options_.height_px, options_.height_px};
  render_shade::ShadeWalls(lighting, pinhole, wall_height_m_, s.wall_t.data(), col_cos_.data(),
                           s.dirs.data(), s.normal_x.data(), s.normal_y.data(),
                           s.base_rgb.data(), width, s.rows.data(), s.wall_rgb.data(), level);
  for (std::size_t x = 0; x < n; ++x) {
    const bool hit = s.wall_index[x] >= 0;
    s.columns[x] = hit ? ColumnHit{s.rows[2 * x], s.rows[2 * x + 1]} : ColumnHit{0, -1};
  }
}

void CameraRenderer::FillRows(double gain, cv::Mat& rgb) const {
  const int width = options_.width_px;
  const int height = options_.height_px;
  Scratch& s = scratch_;
  // The events by row, as lists: row y's start at s.event_head[y] and follow s.event_next
  // (-1 ends). One pass; a row's order does not matter (a column has one event per row at most,
  // and a wall event's colours are the wall's whatever the row).
  s.event_head.assign(static_cast<std::size_t>(height), -1);
  s.event_next.resize(s.events.size());
  for (std::size_t k = 0; k < s.events.size(); ++k) {
    int& head = s.event_head[static_cast<std::size_t>(s.events[k].y)];
    s.event_next[k] = head;
    head = static_cast<int>(k);
  }
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
  s.row_rgb.assign(s.wall_rgb.begin(), s.wall_rgb.end());  // row_bytes
  s.row_mask.assign(row_bytes, 0);
  if (s.noise == nullptr) s.zero_noise.assign(row_bytes, 0);
  const cv::Vec3b ceiling = Shade(kCeiling, gain);
  const SimdLevel level = BestSimdLevel();  // once per frame
  for (int y = 0; y < height; ++y) {
    const auto row = static_cast<std::size_t>(y);
    for (int k = s.event_head[row]; k >= 0; k = s.event_next[static_cast<std::size_t>(k)]) {
      const render_spans::Event& e = s.events[static_cast<std::size_t>(k)];
      const std::size_t at = 3 * static_cast<std::size_t>(e.x);
      // A wall event's colours are already there (row_rgb starts as the walls' colours, and
      // only the other events, of other columns, change it).
      if (!e.wall) std::memcpy(&s.row_rgb[at], e.rgb.val, 3);  // n == 1
      std::memset(&s.row_mask[at], e.covered ? 0xff : 0, 3 * static_cast<std::size_t>(e.n));
    }
    const double depth = floor_depth_m_[row];
    const cv::Vec3b background = depth > 0 ? Shade(kFloor, gain * floor_shade_[row]) : ceiling;
    const std::uint8_t* noise =
        s.noise == nullptr ? s.zero_noise.data() : s.noise + row * s.noise_step;
    WriteRow(rgb.ptr<std::uint8_t>(y), background, s.row_rgb.data(), s.row_mask.data(), noise,
             row_bytes, level);
  }
}

}  // namespace overwatch::sim
