#pragma once
// Renders one pan-tilt camera's RGB frame (CV_8UC3, RGB order) by casting one ray per image
// column through the 2.5D scene: border walls and obstacles neutral grey, cover yellow, the
// endpoint a red/blue checkerboard panel, intruders as coloured cylinders, other robots dark,
// a neutral floor and a light ceiling. Pinhole model, square pixels, level optical axis.
//
// Lighting: colour * gain * max(distance_shading_floor, 1 / (1 + distance_shading_per_m * depth))
//           * (0.75 + 0.25 |cos incidence|).
// Noise: a seeded bank of Gaussian noise, generated once; each frame adds a window of it at the
// offset the caller chose (saturating, as each pixel is written), instead of per-pixel draws.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "overwatch/sim/arena.hpp"
#include "camera_options.hpp"
#include "camera_renderer_columns.hpp"
#include "camera_renderer_spans.hpp"
#include "scene.hpp"

namespace overwatch::sim {

struct CameraView {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world, metres
  double yaw_rad = 0;                                  // optical axis, world
  int robot = -1;                                      // this robot's cylinder is not drawn
  double gain = 1.0;                                   // lighting gain for this frame
  int noise_dx = 0;                                    // noise window, [0, kNoiseMargin)
  int noise_dy = 0;
};

class CameraRenderer {
 public:
  static constexpr int kNoiseMargin = 64;
  static constexpr std::size_t kPoolFrames = 8;

  CameraRenderer(const Arena& arena, const CameraOptions& options, std::uint64_t noise_seed);

  // (Re)allocates rgb only when its size or type differs. Deterministic in its inputs; every
  // pixel is written. An empty rgb gets a recycled buffer: one of the last kPoolFrames this
  // renderer handed out that nobody holds any more (so a caller that renders into a fresh Mat
  // per frame does not page-fault a new allocation every frame).
  // Not thread-safe: one renderer's calls share its scratch buffers.
  void Render(const Scene& scene, const CameraView& view, cv::Mat& rgb) const;

  // Focal length in pixels and the camera-frame angle of column x's centre (+ = left).
  double focal_px() const { return focal_px_; }
  double ColumnAngle(int x) const;

 private:
  // The rows of one column's wall (y0 > y1: no wall).
  struct ColumnHit {
    int y0;
    int y1;
  };
  using ColumnRange = render_columns::ColumnRange;
  // Drops from scratch_.wall_terms the walls no column's ray can hit (outside the field of view).
  void CullWalls(const Eigen::Vector2d& axis) const;
  // Per cylinder, the columns whose rays can hit it (a superset: the others are skipped).
  void FindCylinderColumns(const Scene& scene, const CameraView& view,
                           const Eigen::Vector2d& axis) const;
  // Every column's ray, nearest wall, wall rows and shaded colour (scratch_). axis: unit optical
  // axis in the world (cos, sin of view.yaw_rad), computed once per frame.
  void CastColumns(const Scene& scene, const CameraView& view, const Eigen::Vector2d& axis) const;
  // The frame, row by row, each row in one pass (WriteRow): every column's current colour (set
  // at its events, scratch_.events) where something covers it (a byte mask), else the row's
  // background, plus the noise.
  void FillRows(double gain, cv::Mat& rgb) const;
  // The spans of the panel and of the cylinders of column x, painted over its wall (appended to
  // scratch_.spans).
  void DrawOverlays(const Scene& scene, const CameraView& view, int x) const;
  // Marks the columns where DrawOverlays can add anything (scratch_.overlay).
  void MarkOverlayColumns(const Scene& scene, const CameraView& view) const;
  // The events of column x showing only its wall, merged into the previous column's when they
  // are on the same rows (scratch_.open_start / open_end).
  void AddWallEvents(int x, const ColumnHit& wall) const;
  void DrawPanel(double u, double depth_m, double light) const;
  void DrawCylinders(const Scene& scene, const CameraView& view, const Eigen::Vector2d& dir,
                     int x, double wall_t) const;
  // Inclusive row range showing heights [z0, z1] at perpendicular depth; empty if y0 > y1.
  void Rows(double z0_m, double z1_m, double depth_m, int* y0, int* y1) const;
  double DistanceShade(double depth_m) const;
  cv::Vec3b Shade(const cv::Vec3f& rgb, double factor) const;

  CameraOptions options_;
  double wall_height_m_;
  Endpoint endpoint_;
  double focal_px_;
  double cx_;
  double cy_;
  render_columns::ColumnModel column_model_;
  std::vector<double> col_cos_;  // per column: cos / sin of the camera-frame ray angle
  std::vector<double> col_sin_;
  std::vector<float> floor_depth_m_;  // per row below the horizon: floor depth; 0 above it
  std::vector<double> floor_shade_;   // per row: DistanceShade(floor depth), 0 above the horizon
  cv::Mat noise_bank_;           // CV_8UC3, (H + margin) x (W + margin), mean noise_offset_
  int noise_offset_ = 0;
  // Scratch of Render, reused from frame to frame.
  struct Scratch {
    std::vector<Eigen::Vector2d> dirs;       // per column: the ray (unit, world)
    std::vector<double> wall_t;              // per column: distance to the wall hit, kFarM: none
    std::vector<int> wall_index;             // per column: the wall hit (into walls()), -1: none
    std::vector<ColumnHit> columns;
    std::vector<double> normal_x, normal_y;  // per column: its wall's normal (0: no wall)
    std::vector<double> base_rgb;            // per column: its wall's colour before lighting
    std::vector<int> rows;                   // per column: render_shade's y0, y1
    std::vector<std::uint8_t> wall_rgb;      // per column: the wall's shaded colour
    std::vector<render_spans::Span> spans;   // one column's, in paint order
    std::vector<int> panel_first_row;        // DrawPanel: per square row, its first row in
                                             // the previous panel column (-1: none yet)
    std::vector<int> bounds;                 // ColumnEventsPainted's scratch
    std::vector<std::uint8_t> overlay;       // per column: 1 where the panel or a cylinder can be
    int open_start = -1;                     // AddWallEvents: the last wall-start event, -1: none
    int open_end = -1;                       // AddWallEvents: the last wall-end event, -1: none
    std::vector<render_spans::Event> events;  // every column's colour changes
    std::vector<int> event_head, event_next;  // FillRows: the events of each row, as lists
    std::vector<std::uint8_t> row_rgb;       // FillRows: each column's current colour
    std::vector<std::uint8_t> row_mask;      // FillRows: 0xff x 3 where column x is covered
    std::vector<std::uint8_t> zero_noise;    // FillRows: a row of zeros when there is no noise
    std::vector<WallRayTerms> wall_terms;    // the walls as seen from this frame's camera
    std::vector<ColumnRange> cylinder_columns;  // per cylinder: FindCylinderColumns
    ColumnRange panel_columns{0, -1};        // the columns whose rays can hit the panel
    const std::uint8_t* noise = nullptr;     // this frame's noise at pixel (0, 0); null: none
    std::size_t noise_step = 0;              // bytes per noise row
  };
  mutable Scratch scratch_;
  // Frames handed out for an empty rgb; one whose refcount is back to 1 (only this pool holds
  // it) is reused.
  cv::Mat RecycledFrame() const;
  mutable std::vector<cv::Mat> pool_;
};

inline double CameraRenderer::DistanceShade(double depth_m) const {
  return std::max(options_.distance_shading_floor,
                  1.0 / (1.0 + options_.distance_shading_per_m * depth_m));
}

// Inline (as DistanceShade): called per row and per overlay span, and a call returns the 3 bytes
// through memory, which the caller then reads back wider than they were written.
inline cv::Vec3b CameraRenderer::Shade(const cv::Vec3f& rgb, double factor) const {
  const auto channel = [&](float v) {
    return cv::saturate_cast<std::uint8_t>(v * factor - noise_offset_);
  };
  return {channel(rgb[0]), channel(rgb[1]), channel(rgb[2])};
}

}  // namespace overwatch::sim
