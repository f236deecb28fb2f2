// The renderer tests each wall against the columns WallColumns gives only; that is exact only if
// no other column's ray hits the wall. Checked against the per-ray cast (Scene::CastWalls, which
// tests every wall) from random camera poses in every shipped arena, including poses close to
// walls, at several image widths and fields of view.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "camera_renderer_columns.hpp"
#include "geometry2d.hpp"
#include "overwatch/sim/arena.hpp"
#include "scene.hpp"

namespace overwatch::sim {
namespace {

using render_columns::ColumnModel;
using render_columns::ColumnRange;
using render_columns::WallColumns;

TEST(CameraRendererColumns, EveryRayThatHitsAWallIsInItsColumns) {
  std::mt19937 rng(14);
  int hits = 0;
  for (const std::string name : {"lab", "corridor", "open", "trio", "squad"}) {
    const Arena arena = LoadArena(std::string(OVERWATCH_ARENAS_DIR) + "/" + name + ".yaml");
    const Scene scene(arena);
    std::uniform_real_distribution<double> ux(0.0, arena.size.x());
    std::uniform_real_distribution<double> uy(0.0, arena.size.y());
    std::uniform_real_distribution<double> yaw(-geo::kPi, geo::kPi);
    for (int pose = 0; pose < 200; ++pose) {
      Eigen::Vector2d origin(ux(rng), uy(rng));
      if (pose % 4 == 0) {  // on or right next to a wall's line, where the angles degenerate
        const WallSegment& w = scene.walls()[static_cast<std::size_t>(pose) % scene.walls().size()];
        const double s = std::uniform_real_distribution<double>(-0.5, 1.5)(rng);
        origin = w.a + s * (w.b - w.a) + std::ldexp(1.0, -(pose % 40)) * w.normal;
      }
      const double width = pose % 3 == 0 ? 640 : (pose % 3 == 1 ? 320 : 333);
      const double hfov = (pose % 2 == 0 ? 60.0 : 100.0) * geo::kPi / 180;
      const double focal = 0.5 * width / std::tan(0.5 * hfov);
      const ColumnModel model{static_cast<int>(width), 0.5 * width, focal, 0.5 * hfov};
      const double a = yaw(rng);
      const Eigen::Vector2d axis(std::cos(a), std::sin(a));
      for (int x = 0; x < model.width; ++x) {
        const double angle = std::atan2(model.cx - (x + 0.5), focal);
        const double c = std::cos(angle);
        const double s = std::sin(angle);
        const Eigen::Vector2d dir(axis.x() * c - axis.y() * s, axis.y() * c + axis.x() * s);
        const auto hit = scene.CastWalls(origin, dir, 1e4);
        if (!hit) continue;
        ++hits;
        const WallSegment& w = scene.walls()[static_cast<std::size_t>(hit->index)];
        const ColumnRange r = WallColumns(model, axis, w.a - origin, w.b - origin);
        ASSERT_TRUE(x >= r.lo && x <= r.hi)
            << name << " pose " << pose << " column " << x << " hits wall " << hit->index
            << " outside its columns [" << r.lo << ", " << r.hi << "]";
      }
    }
  }
  EXPECT_GT(hits, 100000);  // the rays did hit walls
}

TEST(CameraRendererColumns, WallsOutOfViewGetNoColumns) {
  const ColumnModel model{320, 160, 277.0, 0.5236};
  const Eigen::Vector2d axis(1, 0);
  // Behind the camera, and well to the left of the field of view.
  const ColumnRange behind = WallColumns(model, axis, {-2, -1}, {-2, 1});
  EXPECT_GT(behind.lo, behind.hi);
  const ColumnRange left = WallColumns(model, axis, {1, 3}, {2, 5});
  EXPECT_GT(left.lo, left.hi);
  // Straight ahead: the middle columns, not the edges.
  const ColumnRange ahead = WallColumns(model, axis, {3, 0.1}, {3, -0.1});
  EXPECT_LE(ahead.lo, 160);
  EXPECT_GE(ahead.hi, 159);
  EXPECT_GT(ahead.lo, 100);
  EXPECT_LT(ahead.hi, 220);
}

}  // namespace
}  // namespace overwatch::sim
