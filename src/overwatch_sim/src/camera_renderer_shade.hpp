#pragma once
// Internal to camera_renderer.cpp: each column's wall rows and shaded colour, from the distance
// its ray travelled to the wall. The arithmetic of the lighting and the pinhole rows
// (camera_renderer.hpp), written once per column here so that it can run 4 columns per AVX2 step
// (SimdLevel kAvx2, the default when the CPU has it): the same operations in the same order, no
// fused multiply-add, so the same rows and bytes as one column at a time.
#include <cstdint>

#include <Eigen/Core>

#include "simd_level.hpp"

namespace overwatch::sim::render_shade {

struct Lighting {
  double gain;          // this frame's
  double floor;         // distance_shading_floor
  double per_m;         // distance_shading_per_m
  double noise_offset;  // subtracted from every channel (the noise's mean is added back)
};

struct Pinhole {
  double cy;
  double focal_px;
  double mount_height_m;
  double limit;  // |row coordinate| clamp (keeps the integer conversions in range)
  int height;
};

// Column x's wall: the ray dirs[x] hit it at distance t[x] (perpendicular depth t[x] * cos_x[x])
// on a face of unit normal (nx[x], ny[x]) and base colour base[3x .. 3x + 2]. Sets rows[2x],
// rows[2x + 1] to the rows showing heights [0, wall_height_m] (clipped to the frame; y0 > y1:
// none) and rgb[3x .. 3x + 2] to the shaded colour:
//   light = gain * (0.75 + 0.25 |dir . n|) * max(floor, 1 / (1 + per_m * depth)),
//   channel = saturate(round(base * light - noise_offset)).
// Every input finite, depth > 0. Every level gives the same rows and bytes.
void ShadeWalls(const Lighting& lighting, const Pinhole& pinhole, double wall_height_m,
                const double* t, const double* cos_x, const Eigen::Vector2d* dirs,
                const double* nx, const double* ny, const double* base, int count, int* rows,
                std::uint8_t* rgb, SimdLevel level = BestSimdLevel());

}  // namespace overwatch::sim::render_shade
