// The camera frames of the shipped arenas, pinned by a digest: a change to the renderer that
// alters any pixel of these frames (and so, possibly, a mission outcome) fails here. The frames
// cover walls, cover, the panel, robots and intruders at two image sizes, with noise and gain.
// Update the digests only for a deliberate change of what the camera shows.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "overwatch/sim/world.hpp"
#include "sim_test_util.hpp"
#include "simd_level.hpp"

namespace overwatch::sim {
namespace {

// FNV-1a over the pixels of a frame, chained.
std::uint64_t Digest(const cv::Mat& rgb, std::uint64_t h) {
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
    for (std::size_t i = 0; i < rgb.cols * rgb.elemSize(); ++i) {
      h = (h ^ p[i]) * 0x100000001b3ull;
    }
  }
  return h;
}

// Both robots turn in place while panning both cameras across their range; a frame of every
// camera every 0.5 s for 12 s (the intruders walk meanwhile).
std::uint64_t ArenaDigest(const std::string& arena, int width, int height) {
  robot::RobotConfig config = test::AtrvJr();
  config.camera.width_px = width;
  config.camera.height_px = height;
  World world(LoadArena(std::string(OVERWATCH_ARENAS_DIR) + "/" + arena + ".yaml"), SimOptions{},
              config, 5);
  std::uint64_t h = 0xcbf29ce484222325ull;
  robot::CameraFrame frame;
  for (int k = 0; k < 24; ++k) {
    for (const std::string& r : world.robot_names()) {
      world.SetCommand(r, {0.1, 0.6});
      for (int c = 0; c < 2; ++c) world.SetPan(r, c, (c == 0 ? 1.0 : -1.0) * (0.15 * (k % 12) - 0.8));
    }
    world.Step(0.5);
    for (const std::string& r : world.robot_names()) {
      for (int c = 0; c < 2; ++c) {
        world.RenderCameraInto(r, c, frame);
        h = Digest(frame.rgb, h);
      }
    }
  }
  return h;
}

struct GoldenFrames {
  const char* arena;
  int width;
  int height;
  std::uint64_t digest;
};

void PrintTo(const GoldenFrames& g, std::ostream* os) {  // gtest's name for a case
  *os << g.arena << " " << g.width << "x" << g.height;
}

const GoldenFrames kGoldenFrames[] = {
    {"lab", 320, 240, 5212286663305370116u},
    {"corridor", 320, 240, 3137900985719380006u},
    {"open", 320, 240, 15314125850175604915u},
    {"lab", 640, 480, 17228119209459776384u},
    {"open", 333, 251, 9663704406306000451u},
    // The team arenas (three and four robots), pinned before the renderer's wall pass went
    // wall by wall (each wall against the columns that can see it).
    {"trio", 320, 240, 13787869628704357915u},
    {"squad", 320, 240, 17530885432420384709u},
    {"squad", 640, 480, 14887350722499703864u},
};

// At the CPU's best SIMD level (what runs in production).
TEST(CameraRendererGolden, ShippedArenaFramesAreUnchanged) {
  for (const GoldenFrames& g : kGoldenFrames) {
    EXPECT_EQ(ArenaDigest(g.arena, g.width, g.height), g.digest)
        << g.arena << " " << g.width << "x" << g.height;
  }
}

// The same frames at SimdLevel kBaseline, what an x86-64 CPU without AVX2 runs: the walls'
// casts and shading at their scalar reference, the row pass with SSE2 vectors (its scalar loop,
// never run whole on x86-64, is checked against both in render_simd_levels_test.cpp). One case
// per test, so each stays short.
class CameraRendererGoldenWithoutAvx2 : public ::testing::TestWithParam<GoldenFrames> {
 protected:
  void SetUp() override { ASSERT_EQ(LimitSimdLevel(SimdLevel::kBaseline), SimdLevel::kBaseline); }
  void TearDown() override { LimitSimdLevel(best_); }
  const SimdLevel best_ = BestSimdLevel();
};

TEST_P(CameraRendererGoldenWithoutAvx2, ShippedArenaFramesAreUnchanged) {
  const GoldenFrames& g = GetParam();
  EXPECT_EQ(ArenaDigest(g.arena, g.width, g.height), g.digest);
}

INSTANTIATE_TEST_SUITE_P(
    Frames, CameraRendererGoldenWithoutAvx2, ::testing::ValuesIn(kGoldenFrames),
    [](const ::testing::TestParamInfo<GoldenFrames>& info) {
      return std::string(info.param.arena) + "_" + std::to_string(info.param.width) + "x" +
             std::to_string(info.param.height);
    });

// RenderCamera hands out recycled buffers: a frame still held must never be drawn over, and one
// released is reused instead of a new allocation.
TEST(CameraRendererGolden, HeldFramesAreNeverReused) {
  World world(LoadArena(std::string(OVERWATCH_ARENAS_DIR) + "/lab.yaml"), SimOptions{},
              test::AtrvJr(), 3);
  std::vector<cv::Mat> held;
  std::vector<cv::Mat> copies;
  for (int k = 0; k < 12; ++k) {  // more than the pool holds
    world.SetCommand("r4", {0.2, 0.5});
    world.Step(0.2);
    held.push_back(world.RenderCamera("r4", k % 2).rgb);
    copies.push_back(held.back().clone());
  }
  for (int k = 0; k < 20; ++k) {  // renders while all of them are held
    world.Step(0.2);
    world.RenderCamera("r4", 0);
  }
  for (std::size_t i = 0; i < held.size(); ++i) {
    EXPECT_EQ(cv::norm(held[i], copies[i], cv::NORM_INF), 0.0) << "frame " << i;
  }
  const std::uint8_t* released = held.front().data;
  held.clear();
  bool reused = false;
  for (int k = 0; k < 20 && !reused; ++k) reused = world.RenderCamera("r4", 0).rgb.data == released;
  EXPECT_TRUE(reused);
}

}  // namespace
}  // namespace overwatch::sim
