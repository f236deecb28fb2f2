// White-box test of the renderer's vector loops (simd_level.hpp): at every level this CPU runs,
// render_shade::ShadeWalls, Scene::CastWallOver and render_pixels::WriteRow must give the scalar
// reference's results bit for bit, on the same inputs: seeded random ones at counts that are and
// are not multiples of the vector width, and the edge cases of each (walls edge-on, very near and
// far, rounding ties, rays parallel to a wall, hits exactly at an end, no hit). The golden frames
// at the scalar level are in camera_renderer_golden_test.cpp.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "camera_renderer_pixels.hpp"
#include "camera_renderer_shade.hpp"
#include "scene.hpp"
#include "simd_level.hpp"

namespace overwatch::sim {
namespace {

// The levels above kScalar this CPU runs (kBaseline always).
std::vector<SimdLevel> SimdLvAboveScalar() {
  std::vector<SimdLevel> levels;
  for (SimdLevel level : {SimdLevel::kBaseline, SimdLevel::kAvx2}) {
    if (level <= BestSimdLevel()) levels.push_back(level);
  }
  return levels;
}

std::uint64_t SimdLvBits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

const int kSimdLvCounts[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 13, 16, 17, 31, 320, 333, 639, 640};

// ----- ShadeWalls -----

struct SimdLvShadeInput {
  render_shade::Lighting lighting{1, 0, 0, 0};
  render_shade::Pinhole pinhole{0, 0, 0, 0, 0};
  double wall_height_m = 0;
  std::vector<double> t, cos_x, nx, ny, base;
  std::vector<Eigen::Vector2d> dirs;
  void Resize(int count) {
    const auto n = static_cast<std::size_t>(count);
    t.resize(n);
    cos_x.resize(n);
    nx.resize(n);
    ny.resize(n);
    base.resize(3 * n);
    dirs.resize(n);
  }
};

struct SimdLvShadeOutput {
  std::vector<int> rows;
  std::vector<std::uint8_t> rgb;
};

SimdLvShadeOutput SimdLvShade(const SimdLvShadeInput& in, SimdLevel level) {
  const int count = static_cast<int>(in.t.size());
  // Stale contents that no path writes, so an unwritten entry shows.
  SimdLvShadeOutput out{std::vector<int>(2 * in.t.size(), -777),
                        std::vector<std::uint8_t>(3 * in.t.size(), 0x5a)};
  render_shade::ShadeWalls(in.lighting, in.pinhole, in.wall_height_m, in.t.data(),
                           in.cos_x.data(), in.dirs.data(), in.nx.data(), in.ny.data(),
                           in.base.data(), count, out.rows.data(), out.rgb.data(), level);
  return out;
}

void SimdLvExpectShadeLevelsAgree(const SimdLvShadeInput& in, const char* what) {
  const SimdLvShadeOutput scalar = SimdLvShade(in, SimdLevel::kScalar);
  for (SimdLevel level : SimdLvAboveScalar()) {
    const SimdLvShadeOutput other = SimdLvShade(in, level);
    for (std::size_t x = 0; x < in.t.size(); ++x) {
      ASSERT_EQ(other.rows[2 * x], scalar.rows[2 * x])
          << what << ", " << to_string(level) << ", count " << in.t.size() << ", column " << x;
      ASSERT_EQ(other.rows[2 * x + 1], scalar.rows[2 * x + 1])
          << what << ", " << to_string(level) << ", count " << in.t.size() << ", column " << x;
      for (std::size_t c = 0; c < 3; ++c) {
        ASSERT_EQ(other.rgb[3 * x + c], scalar.rgb[3 * x + c])
            << what << ", " << to_string(level) << ", count " << in.t.size() << ", column " << x
            << " channel " << c;
      }
    }
  }
}

// A random camera and lighting, and count random columns; depth spans 1 mm to 1 km.
SimdLvShadeInput SimdLvRandomShade(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SimdLvShadeInput in;
  const int height = 120 + static_cast<int>(u(rng) * 400);
  in.lighting = {0.4 + 1.2 * u(rng), 0.5 * u(rng), 0.3 * u(rng),
                 static_cast<double>(static_cast<int>(u(rng) * 20))};
  in.pinhole = {0.5 * height - 0.5 + (u(rng) - 0.5), 100 + 600 * u(rng), 0.2 + 0.8 * u(rng),
                4.0 * height, height};
  in.wall_height_m = 0.3 + 2.5 * u(rng);
  in.Resize(count);
  for (std::size_t x = 0; x < in.t.size(); ++x) {
    in.t[x] = std::pow(10.0, -3 + 6 * u(rng));
    in.cos_x[x] = 0.5 + 0.5 * u(rng);
    const double a = 2 * M_PI * u(rng);
    const double b = 2 * M_PI * u(rng);
    in.dirs[x] = Eigen::Vector2d(std::cos(a), std::sin(a));
    in.nx[x] = std::cos(b);
    in.ny[x] = std::sin(b);
    for (std::size_t c = 0; c < 3; ++c) in.base[3 * x + c] = 300 * u(rng) - 20;
  }
  return in;
}

TEST(RenderSimdLevels, ShadeWallsRandomColumnsMatchScalar) {
  std::mt19937 rng(20261218);
  for (int round = 0; round < 8; ++round) {
    for (int count : kSimdLvCounts) {
      SimdLvExpectShadeLevelsAgree(SimdLvRandomShade(rng, count), "random");
    }
  }
}

TEST(RenderSimdLevels, ShadeWallsEdgeCasesMatchScalar) {
  std::mt19937 rng(7);
  for (int count : {5, 13, 333}) {
    SimdLvShadeInput in = SimdLvRandomShade(rng, count);
    for (std::size_t x = 0; x < in.t.size(); ++x) {
      const double a = in.dirs[x].x() == 0 ? 0.3 : std::atan2(in.dirs[x].y(), in.dirs[x].x());
      switch (x % 6) {
        case 0:  // edge-on: the normal across the ray, dot exactly 0
          in.nx[x] = (x % 12 == 0 ? -1 : 1) * in.dirs[x].y();
          in.ny[x] = (x % 12 == 0 ? 1 : -1) * in.dirs[x].x();
          break;
        case 1:  // face-on, either side
          in.nx[x] = (x % 12 == 1 ? 1 : -1) * std::cos(a);
          in.ny[x] = (x % 12 == 1 ? 1 : -1) * std::sin(a);
          break;
        case 2: in.t[x] = 1e-6; break;   // very near: both rows clamp to the frame
        case 3: in.t[x] = 1e7; break;    // very far: both rows at the horizon
        case 4: in.t[x] = 1e-300; break; // nearer than any row range
        default: in.t[x] = std::ldexp(1.0, static_cast<int>(x % 9)); break;
      }
    }
    SimdLvExpectShadeLevelsAgree(in, "edge cases");
  }
}

// Rows at exact integers and colours at exact halves: the rounding of ceil and of cvRound.
TEST(RenderSimdLevels, ShadeWallsRoundingTiesMatchScalarAndTheContract) {
  SimdLvShadeInput in;
  in.lighting = {1.0, 0.0, 0.0, 0.0};                  // light = incidence, 1 face-on
  in.pinhole = {120.5, 256.0, 0.5, 4.0 * 240, 240};   // top_num = 256 (wall height 1.5)
  in.wall_height_m = 1.5;
  in.Resize(11);
  for (std::size_t x = 0; x < in.t.size(); ++x) {
    in.t[x] = std::ldexp(1.0, static_cast<int>(x) - 1);  // 256 / depth: exact powers of two
    in.cos_x[x] = 1;
    in.dirs[x] = Eigen::Vector2d(1, 0);
    in.nx[x] = x % 2 == 0 ? 1 : -1;
    in.ny[x] = 0;
    in.base[3 * x] = 100.5 + static_cast<double>(x);  // ties: to even
    in.base[3 * x + 1] = 300;                          // saturates high
    in.base[3 * x + 2] = -3;                           // saturates low
  }
  SimdLvExpectShadeLevelsAgree(in, "ties");
  const SimdLvShadeOutput out = SimdLvShade(in, BestSimdLevel());
  for (std::size_t x = 0; x < in.t.size(); ++x) {
    const int even = 100 + static_cast<int>(x) + (x % 2 == 0 ? 0 : 1);
    EXPECT_EQ(out.rgb[3 * x], even) << x;
    EXPECT_EQ(out.rgb[3 * x + 1], 255) << x;
    EXPECT_EQ(out.rgb[3 * x + 2], 0) << x;
    // v_top - 0.5 = 120 - 256 / depth, an integer: its own ceiling (clipped to row 0).
    const int top = 120 - static_cast<int>(std::ldexp(256.0, 1 - static_cast<int>(x)));
    EXPECT_EQ(out.rows[2 * x], std::max(0, top)) << x;
  }
}

// ----- CastWallOver -----

WallRayTerms SimdLvTerms(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& origin, int index) {
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ao = a - origin;
  return {ab, ao, ao.x() * ab.y() - ao.y() * ab.x(), index};  // as Scene::WallTermsFrom
}

struct SimdLvCast {
  std::vector<double> best_t;
  std::vector<int> best_index;
};

// Every wall in order over the rays, from max_t_m / -1.
SimdLvCast SimdLvCastAll(const std::vector<WallRayTerms>& walls,
                         const std::vector<Eigen::Vector2d>& dirs, double max_t_m,
                         SimdLevel level) {
  SimdLvCast out{std::vector<double>(dirs.size(), max_t_m), std::vector<int>(dirs.size(), -1)};
  const int count = static_cast<int>(dirs.size());
  for (const WallRayTerms& w : walls) {
    Scene::CastWallOver(w, dirs.data(), count, out.best_t.data(), out.best_index.data(), level);
  }
  return out;
}

// Asserts every level's casts equal the scalar's; returns the scalar's.
SimdLvCast SimdLvExpectCastLevelsAgree(const std::vector<WallRayTerms>& walls,
                                       const std::vector<Eigen::Vector2d>& dirs, double max_t_m,
                                       const char* what) {
  const SimdLvCast scalar = SimdLvCastAll(walls, dirs, max_t_m, SimdLevel::kScalar);
  for (SimdLevel level : SimdLvAboveScalar()) {
    const SimdLvCast other = SimdLvCastAll(walls, dirs, max_t_m, level);
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      EXPECT_EQ(SimdLvBits(other.best_t[k]), SimdLvBits(scalar.best_t[k]))
          << what << ", " << to_string(level) << ", ray " << k << " of " << dirs.size() << ": "
          << other.best_t[k] << " vs " << scalar.best_t[k];
      EXPECT_EQ(other.best_index[k], scalar.best_index[k])
          << what << ", " << to_string(level) << ", ray " << k << " of " << dirs.size();
    }
  }
  return scalar;
}

TEST(RenderSimdLevels, CastWallOverRandomRaysAndWallsMatchScalar) {
  std::mt19937 rng(589);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int hits = 0;
  int misses = 0;
  for (int round = 0; round < 6; ++round) {
    const Eigen::Vector2d origin(u(rng), u(rng));
    std::vector<WallRayTerms> walls;
    for (int i = 0; i < 40; ++i) {
      const Eigen::Vector2d a(u(rng), u(rng));
      const Eigen::Vector2d b = i % 5 == 0 ? Eigen::Vector2d(a + Eigen::Vector2d(0, u(rng)))
                                           : Eigen::Vector2d(u(rng), u(rng));
      walls.push_back(SimdLvTerms(a, b, origin, i));
    }
    for (int count : kSimdLvCounts) {
      std::vector<Eigen::Vector2d> dirs;
      for (int k = 0; k < count; ++k) {
        const double a = angle(rng);
        dirs.emplace_back(std::cos(a), std::sin(a));
      }
      const double max_t = round % 2 == 0 ? 100.0 : 6.0;
      const SimdLvCast scalar = SimdLvExpectCastLevelsAgree(walls, dirs, max_t, "random");
      for (int index : scalar.best_index) (index >= 0 ? hits : misses) += 1;
    }
  }
  EXPECT_GT(hits, 1000);  // both outcomes well represented
  EXPECT_GT(misses, 100);
}

TEST(RenderSimdLevels, CastWallOverEdgeCasesMatchScalarAndTheContract) {
  const Eigen::Vector2d o(0, 0);
  // Wall 0: x = 2, y in [-2, 2]; wall 1 the same, later (ties go to wall 0); wall 2 on the
  // origin's line (t's numerator 0: never hit); wall 3 horizontal, y = 1, x in [-5, 5].
  const std::vector<WallRayTerms> walls = {
      SimdLvTerms({2, -2}, {2, 2}, o, 0), SimdLvTerms({2, -2}, {2, 2}, o, 1),
      SimdLvTerms({-1, 0}, {-3, 0}, o, 2), SimdLvTerms({-5, 1}, {5, 1}, o, 3)};
  const double r = std::sqrt(0.5);
  std::vector<Eigen::Vector2d> dirs = {
      {1, 0},                     // 0: wall 0 face-on at t = 2
      {r, -r},                    // 1: wall 0 exactly at its end a (s = 0)
      {r, r},                     // 2: wall 3 at (1, 1), before wall 0's end b
      {-1, 0},                    // 3: along wall 2's line, away from wall 0: no hit
      {0, 1},                     // 4: wall 3 at t = 1, parallel to wall 0
      {1, 0},                     // 5: parallel to wall 3 (denominator exactly 0)
      {0, -1},                    // 6: no hit at all
      {1, 1e-13},                 // 7: wall 0; |denominator| for wall 3 about 1e-12
      {1, 0.99999999999},         // 8: wall 3 just before (1, 1)
      {-r, -r},                   // 9: away from everything
      {1, std::nextafter(1.0, 2.0)},  // 10: just past wall 0's end b, onto wall 3
  };
  for (int copies = 0; copies < 3; ++copies) {  // 11, 22, 33 rays: every lane position
    const std::vector<Eigen::Vector2d> base(dirs.begin(), dirs.begin() + 11);
    if (copies > 0) dirs.insert(dirs.end(), base.begin(), base.end());
    for (double max_t : {100.0, 2.0, 1.0}) {  // 2: a hit at exactly best_t is not nearer
      const SimdLvCast s = SimdLvExpectCastLevelsAgree(walls, dirs, max_t, "edge cases");
      if (max_t != 100.0) continue;
      for (std::size_t k = 0; k < dirs.size(); k += 11) {
        EXPECT_EQ(s.best_index[k + 0], 0);
        EXPECT_EQ(s.best_t[k + 0], 2.0);
        EXPECT_EQ(s.best_index[k + 1], 0);  // the end itself is on the wall
        EXPECT_EQ(s.best_index[k + 2], 3);
        EXPECT_EQ(s.best_index[k + 3], -1);
        EXPECT_EQ(s.best_index[k + 4], 3);
        EXPECT_EQ(s.best_t[k + 4], 1.0);
        EXPECT_EQ(s.best_index[k + 5], 0);
        EXPECT_EQ(s.best_index[k + 6], -1);
        EXPECT_EQ(s.best_t[k + 6], 100.0);
        EXPECT_EQ(s.best_index[k + 7], 0);
        EXPECT_EQ(s.best_index[k + 9], -1);
        EXPECT_EQ(s.best_index[k + 10], 3);
      }
    }
  }
  // Exactly at each end of a wall seen alone (s = 0 and s = 1 exactly: hits).
  const std::vector<WallRayTerms> wall0 = {walls[0]};
  const std::vector<Eigen::Vector2d> ends = {{r, -r}, {r, r}, {r, -r}, {r, r}, {r, r}};
  const SimdLvCast s = SimdLvExpectCastLevelsAgree(wall0, ends, 100.0, "ends");
  for (std::size_t k = 0; k < ends.size(); ++k) EXPECT_EQ(s.best_index[k], 0) << k;
}

// ----- WriteRow -----

TEST(RenderSimdLevels, WriteRowMatchesScalar) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  const cv::Vec3b background(17, 128, 250);
  for (std::size_t bytes : {0, 1, 3, 15, 16, 17, 31, 32, 47, 48, 95, 96, 97, 191, 960, 999, 1920}) {
    std::vector<std::uint8_t> colour(bytes), mask(bytes), noise(bytes);
    for (std::size_t i = 0; i < bytes; ++i) {
      colour[i] = static_cast<std::uint8_t>(byte(rng));
      mask[i] = (i / 3) % 3 == 0 ? 0xff : 0;
      noise[i] = static_cast<std::uint8_t>(byte(rng) % 4 == 0 ? byte(rng) : byte(rng) % 8);
    }
    std::vector<std::uint8_t> scalar(bytes + 1, 0x3c);  // one past the end: never written
    render_pixels::WriteRow(scalar.data(), background, colour.data(), mask.data(), noise.data(),
                            bytes, SimdLevel::kScalar);
    for (std::size_t i = 0; i < bytes; ++i) {  // the contract
      const int v = (mask[i] != 0 ? colour[i] : background[static_cast<int>(i % 3)]) + noise[i];
      ASSERT_EQ(scalar[i], v > 255 ? 255 : v) << bytes << " " << i;
    }
    for (SimdLevel level : SimdLvAboveScalar()) {
      std::vector<std::uint8_t> other(bytes + 1, 0x3c);
      render_pixels::WriteRow(other.data(), background, colour.data(), mask.data(), noise.data(),
                              bytes, level);
      EXPECT_EQ(other, scalar) << to_string(level) << ", " << bytes << " bytes";
    }
  }
}

TEST(RenderSimdLevels, LimitSimdLevelCapsTheDefault) {
  const SimdLevel best = BestSimdLevel();
  EXPECT_EQ(LimitSimdLevel(SimdLevel::kScalar), SimdLevel::kScalar);
  EXPECT_EQ(BestSimdLevel(), SimdLevel::kScalar);
  EXPECT_EQ(LimitSimdLevel(SimdLevel::kAvx2), best);  // never above the CPU's
  EXPECT_EQ(BestSimdLevel(), best);
}

}  // namespace
}  // namespace overwatch::sim
