// The panel and the cylinders of one column, as spans over its wall (camera_renderer.hpp).
#include <algorithm>
#include <cmath>

#include "camera_renderer.hpp"
#include "camera_renderer_pixels.hpp"
#include "geometry2d.hpp"

namespace overwatch::sim {
namespace {

using render_pixels::CeilToInt;

// Base colours (RGB, 0-255 before lighting), as camera_renderer.cpp's.
const cv::Vec3f kRobotDark(60, 60, 64);
const cv::Vec3f kPanelRed(215, 35, 35);
const cv::Vec3f kPanelBlue(35, 55, 210);

double Incidence(const Eigen::Vector2d& dir, const Eigen::Vector2d& normal) {
  return 0.75 + 0.25 * std::abs(dir.dot(normal));
}

}  // namespace

inline void CameraRenderer::Rows(double z0_m, double z1_m, double depth_m, int* y0, int* y1) const {
  const double limit = 4.0 * options_.height_px;  // keeps the casts below in range
  const double v_top = std::clamp(cy_ - focal_px_ * (z1_m - options_.mount_height_m) / depth_m,
                                  -limit, limit);
  const double v_bottom = std::clamp(cy_ - focal_px_ * (z0_m - options_.mount_height_m) / depth_m,
                                     -limit, limit);
  *y0 = std::max(0, CeilToInt(v_top - 0.5));
  *y1 = std::min(options_.height_px - 1, CeilToInt(v_bottom - 0.5) - 1);
}

void CameraRenderer::DrawOverlays(const Scene& scene, const CameraView& view, int x) const {
  const auto at = static_cast<std::size_t>(x);
  const Eigen::Vector2d& dir = scratch_.dirs[at];
  const double wall_t = scratch_.wall_t[at];
  const double c = col_cos_[at];
  const WallSegment& panel = scene.panel();
  double u = 0;
  const bool panel_reach = x >= scratch_.panel_columns.lo && x <= scratch_.panel_columns.hi;
  const auto panel_t = panel_reach ? geo::RaySegment(view.position, dir, panel.a, panel.b, &u)
                                   : std::nullopt;
  if (panel_t && *panel_t <= wall_t + 0.01 && dir.dot(panel.normal) < 0) {
    const double depth = *panel_t * c;
    const double light = view.gain * Incidence(dir, panel.normal) * DistanceShade(depth);
    DrawPanel(u, depth, light);
  }
  DrawCylinders(scene, view, dir, x, wall_t);
}

// Square (i, j) counts from the viewer's top-left; even i + j is red.
void CameraRenderer::DrawPanel(double u, double depth_m, double light) const {
  const double half = 0.5 * endpoint_.width_m;
  const double top = endpoint_.center_height_m + half;
  int y0 = 0;
  int y1 = -1;
  Rows(endpoint_.center_height_m - half, top, depth_m, &y0, &y1);
  const int n = endpoint_.squares;
  const int i = std::min(n - 1, static_cast<int>(u * n));
  const cv::Vec3b red = Shade(kPanelRed, light);
  const cv::Vec3b blue = Shade(kPanelBlue, light);
  // The square row of image row y. It never decreases with y (every operation is monotonic for
  // depth_m, focal_px_ > 0), so square row k starts at the first row y of [y0, y1 + 1] with
  // square_row(y) >= k (y1 + 1: not shown), and the squares are the runs between those rows.
  const auto square_row = [&](int y) {
    const double z = options_.mount_height_m + (cy_ - (y + 0.5)) * depth_m / focal_px_;
    return std::clamp(static_cast<int>((top - z) / endpoint_.width_m * n), 0, n - 1);
  };
  if (y0 > y1) return;
  // The previous panel column's first rows are tried first: adjacent columns' depths differ
  // little, so they are usually this column's too. Row b is square row k's first exactly when
  // the row before it is in a square row < k (or is y0 - 1) and b's is >= k (or b is y1 + 1);
  // each check is independent of the others. Else bisection.
  auto& first = scratch_.panel_first_row;  // [k]: square row k's first row; [0] = y0, [n] = y1 + 1
  first[0] = y0;
  first[static_cast<std::size_t>(n)] = y1 + 1;
  for (int k = 1; k < n; ++k) {
    int& b = first[static_cast<std::size_t>(k)];
    if (b >= y0 && b <= y1 + 1 && (b == y0 || square_row(b - 1) < k) &&
        (b == y1 + 1 || square_row(b) >= k)) {
      continue;
    }
    int lo = y0;
    int hi = y1 + 1;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;  // <= y1
      if (square_row(mid) >= k) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    b = lo;
  }
  for (int j = 0; j < n; ++j) {
    const int from = first[static_cast<std::size_t>(j)];
    const int to = first[static_cast<std::size_t>(j) + 1] - 1;
    if (from <= to) scratch_.spans.push_back({from, to, ((i + j) % 2 == 0) ? red : blue});
  }
}

// Cylinders nearer than the wall, painted far to near.
void CameraRenderer::DrawCylinders(const Scene& scene, const CameraView& view,
                                   const Eigen::Vector2d& dir, int x, double wall_t) const {
  struct Hit {
    double first;  // distance along the ray
    int second;    // cylinder index
  };
  constexpr std::size_t kMaxHits = 16;
  Hit hits[kMaxHits];  // the first `count` are set (trivial: no zeroing per column)
  std::size_t count = 0;
  const auto& cylinders = scene.cylinders();
  for (std::size_t k = 0; k < cylinders.size() && count < kMaxHits; ++k) {
    if (cylinders[k].robot >= 0 && cylinders[k].robot == view.robot) continue;
    const ColumnRange& reach = scratch_.cylinder_columns[k];
    if (x < reach.lo || x > reach.hi) continue;  // this column's ray cannot hit it
    const auto t = geo::RayCircle(view.position, dir, cylinders[k].center, cylinders[k].radius_m);
    if (t && *t < wall_t) hits[count++] = Hit{*t, static_cast<int>(k)};
  }
  std::sort(hits, hits + count, [](const Hit& a, const Hit& b) { return a.first > b.first; });
  const double c = col_cos_[static_cast<std::size_t>(x)];
  for (std::size_t k = 0; k < count; ++k) {
    const Cylinder& cyl = cylinders[static_cast<std::size_t>(hits[k].second)];
    const Eigen::Vector2d normal = (view.position + hits[k].first * dir - cyl.center) / cyl.radius_m;
    const double depth = hits[k].first * c;
    const double light =
        view.gain * Incidence(dir, normal) * DistanceShade(depth);
    const cv::Vec3f base = cyl.material == Material::kRobot
                               ? kRobotDark
                               : cv::Vec3f(cyl.rgb[0], cyl.rgb[1], cyl.rgb[2]);
    int y0 = 0;
    int y1 = -1;
    Rows(0.0, cyl.height_m, depth, &y0, &y1);
    scratch_.spans.push_back({y0, y1, Shade(base, light)});
  }
}

}  // namespace overwatch::sim
