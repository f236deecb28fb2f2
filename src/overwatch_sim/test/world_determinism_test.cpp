// Same arena, options and seed: bit-identical sensor data. Another seed: other noise.
#include <gtest/gtest.h>

#include "overwatch/sim/world.hpp"
#include "sim_test_util.hpp"

namespace overwatch::sim {
namespace {

using test::AtrvJr;

const std::string kDeterminismArenas = OVERWATCH_ARENAS_DIR;

struct Trace {
  std::vector<cv::Mat> frames;
  std::vector<robot::SonarRing> sonar;
  std::vector<double> compass;
  std::vector<Pose2D> odometry;
};

Trace RunLab(std::uint64_t seed) {
  World world(LoadArena(kDeterminismArenas + "/lab.yaml"), SimOptions{}, AtrvJr(), seed);
  Trace trace;
  world.SetCommand("r4", {0.3, 0.1});
  world.SetCommand("r5", {0.2, -0.1});
  world.SetPan("r5", 1, 0.4);
  for (int k = 0; k < 40; ++k) {
    world.Step(0.05);
    for (const std::string& r : world.robot_names()) {
      trace.sonar.push_back(world.Sonar(r));
      trace.compass.push_back(world.Compass(r));
      trace.odometry.push_back(world.Odometry(r).pose);
      if (k % 10 == 0) trace.frames.push_back(world.RenderCamera(r, k % 20 == 0 ? 0 : 1).rgb);
    }
  }
  return trace;
}

bool SameFrames(const Trace& a, const Trace& b) {
  if (a.frames.size() != b.frames.size()) return false;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    if (cv::norm(a.frames[i], b.frames[i], cv::NORM_INF) != 0) return false;
  }
  return true;
}

TEST(WorldDeterminism, SameSeedGivesIdenticalSensorData) {
  const Trace a = RunLab(42);
  const Trace b = RunLab(42);
  EXPECT_TRUE(SameFrames(a, b));
  EXPECT_EQ(a.sonar, b.sonar);
  EXPECT_EQ(a.compass, b.compass);
  for (std::size_t i = 0; i < a.odometry.size(); ++i) {
    EXPECT_EQ(a.odometry[i].x_m, b.odometry[i].x_m);
    EXPECT_EQ(a.odometry[i].yaw_rad, b.odometry[i].yaw_rad);
  }
}

TEST(WorldDeterminism, DifferentSeedGivesDifferentNoise) {
  const Trace a = RunLab(42);
  const Trace b = RunLab(43);
  EXPECT_FALSE(SameFrames(a, b));
  EXPECT_NE(a.sonar, b.sonar);
  EXPECT_NE(a.compass, b.compass);
}

TEST(WorldDeterminism, SamplingOneSensorDoesNotChangeAnother) {
  World a(LoadArena(kDeterminismArenas + "/lab.yaml"), SimOptions{}, AtrvJr(), 5);
  World b(LoadArena(kDeterminismArenas + "/lab.yaml"), SimOptions{}, AtrvJr(), 5);
  for (int k = 0; k < 5; ++k) b.Sonar("r4");  // extra sonar reads only in b
  EXPECT_EQ(a.Compass("r4"), b.Compass("r4"));
  EXPECT_EQ(cv::norm(a.RenderCamera("r4", 0).rgb, b.RenderCamera("r4", 0).rgb, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace overwatch::sim
