#pragma once
// Internal to camera_renderer.cpp (and its tests): which image columns' rays can reach a wall
// or a cylinder, so that the renderer tests each against those columns only.
//
// Column x of a W-wide camera looks at camera-frame angle atan2(cx - (x + 0.5), f) (+ = left of
// the optical axis), which decreases with x and lies within +-hfov / 2 (< 90 deg).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace overwatch::sim::render_columns {

// Columns [lo, hi] (lo > hi: none).
struct ColumnRange {
  int lo;
  int hi;
};

struct ColumnModel {
  int width;         // columns
  double cx;         // principal point, pixels
  double focal_px;
  double half_fov;   // radians, < pi / 2
};

// The columns whose angles can lie in [lo_rad, hi_rad] (camera frame), with one column of margin
// each side; none when the interval misses the field of view.
inline ColumnRange ColumnsOfAngles(const ColumnModel& m, double lo_rad, double hi_rad) {
  const double lo = std::max(lo_rad, -m.half_fov);
  const double hi = std::min(hi_rad, m.half_fov);
  if (!(lo <= hi)) return {1, 0};
  const auto column_at = [&](double angle) { return m.cx - 0.5 - m.focal_px * std::tan(angle); };
  return {std::max(0, static_cast<int>(std::floor(column_at(hi))) - 1),
          std::min(m.width - 1, static_cast<int>(std::ceil(column_at(lo))) + 1)};
}

// A superset of the columns whose rays hit the segment from a to b (both relative to the camera;
// axis: the unit optical axis). The directions of a segment's points, seen from a point off its
// line, sweep the shorter arc between its ends; a segment seen nearly end-on through the camera
// (the arc close to 180 deg, or undefined) gets every column.
inline ColumnRange WallColumns(const ColumnModel& m, const Eigen::Vector2d& axis,
                               const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kMarginRad = 1e-6;  // far above the rounding of the rays and of the casts
  const auto angle = [&](const Eigen::Vector2d& p) {
    return std::atan2(axis.x() * p.y() - axis.y() * p.x(), axis.dot(p));
  };
  const double angle_a = angle(a);
  double arc = angle(b) - angle_a;  // (-2 pi, 2 pi)
  if (arc > kPi) arc -= 2 * kPi;
  if (arc < -kPi) arc += 2 * kPi;
  if (!(std::abs(arc) < kPi - 1e-3)) return {0, m.width - 1};
  double lo = std::min(angle_a, angle_a + arc) - kMarginRad;
  double hi = std::max(angle_a, angle_a + arc) + kMarginRad;
  // Of the arc's copies 2 pi apart, only the one centred within +-pi can meet the field of view.
  const double mid = 0.5 * (lo + hi);
  if (mid > kPi) {
    lo -= 2 * kPi;
    hi -= 2 * kPi;
  } else if (mid < -kPi) {
    lo += 2 * kPi;
    hi += 2 * kPi;
  }
  return ColumnsOfAngles(m, lo, hi);
}

}  // namespace overwatch::sim::render_columns
