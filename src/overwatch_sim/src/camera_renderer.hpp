#pragma once
// Renders one pan-tilt camera's RGB frame (CV_8UC3, RGB order) by casting one ray per image
// column through the 2.5D scene: border walls and obstacles neutral grey, cover yellow, the
// endpoint a red/blue checkerboard panel, intruders as coloured cylinders, other robots dark,
// a neutral floor and a light ceiling. Pinhole model, square pixels, level optical axis.
//
// Lighting: colour * gain * max(distance_shading_floor, 1 / (1 + distance_shading_per_m * depth))
//           * (0.75 + 0.25 |cos incidence|).
// Noise: a seeded bank of Gaussian noise, generated once; each frame adds a window of it at the
// offset the caller chose, so a frame costs one saturating add instead of per-pixel draws.
#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "overwatch/sim/arena.hpp"
#include "camera_options.hpp"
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

  CameraRenderer(const Arena& arena, const CameraOptions& options, std::uint64_t noise_seed);

  // (Re)allocates rgb only when its size or type differs. Deterministic in its inputs.
  void Render(const Scene& scene, const CameraView& view, cv::Mat& rgb) const;

  // Focal length in pixels and the camera-frame angle of column x's centre (+ = left).
  double focal_px() const { return focal_px_; }
  double ColumnAngle(int x) const;

 private:
  void FillBackground(double gain, cv::Mat& rgb) const;
  // axis: unit optical axis in the world (cos, sin of view.yaw_rad), computed once per frame.
  void RenderColumn(const Scene& scene, const CameraView& view, const Eigen::Vector2d& axis, int x,
                    cv::Mat& rgb) const;
  void DrawPanel(int x, double u, double depth_m, double light, cv::Mat& rgb) const;
  void DrawCylinders(const Scene& scene, const CameraView& view, const Eigen::Vector2d& dir,
                     int x, double wall_t, cv::Mat& rgb) const;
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
  std::vector<double> col_cos_;  // per column: cos / sin of the camera-frame ray angle
  std::vector<double> col_sin_;
  std::vector<float> floor_depth_m_;  // per row below the horizon: floor depth; 0 above it
  cv::Mat noise_bank_;           // CV_8UC3, (H + margin) x (W + margin), mean noise_offset_
  int noise_offset_ = 0;
};

}  // namespace overwatch::sim
