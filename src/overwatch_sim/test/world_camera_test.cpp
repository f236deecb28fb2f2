// Camera frames: format, beacon and cover where geometry puts them, robots and intruders seen.
#include <cmath>

#include <gtest/gtest.h>

#include "overwatch/sim/world.hpp"
#include "sim_test_util.hpp"

namespace overwatch::sim {
namespace {

using test::AtrvJr;

using test::Ideal;
using test::Room;

// Coarse colour tests on RGB pixels (deliberately independent of overwatch_core's classifier).
bool IsRed(const cv::Vec3b& p) { return p[0] > 120 && p[1] < 80 && p[2] < 80; }
bool IsBlue(const cv::Vec3b& p) { return p[2] > 120 && p[0] < 80 && p[1] < 100; }
bool IsYellow(const cv::Vec3b& p) { return p[0] > 150 && p[1] > 130 && p[2] < 80; }
bool IsGreen(const cv::Vec3b& p) { return p[1] > 110 && p[0] < 80 && p[2] < 100; }
bool IsDark(const cv::Vec3b& p) { return p[0] < 75 && p[1] < 75 && p[2] < 80; }

struct Blob {
  int count = 0;
  double mean_x = 0;
  double mean_y = 0;
};

template <typename Pred>
Blob Find(const cv::Mat& rgb, Pred pred) {
  Blob b;
  for (int y = 0; y < rgb.rows; ++y) {
    for (int x = 0; x < rgb.cols; ++x) {
      if (!pred(rgb.at<cv::Vec3b>(y, x))) continue;
      ++b.count;
      b.mean_x += x + 0.5;
      b.mean_y += y + 0.5;
    }
  }
  if (b.count > 0) {
    b.mean_x /= b.count;
    b.mean_y /= b.count;
  }
  return b;
}

// Image column of a world point seen by camera `cam` (pinhole, + angle = left of the axis).
double ProjectColumn(const World& world, const std::string& robot, int cam,
                     const Eigen::Vector2d& p) {
  const Pose2D c = world.CameraPose(robot, cam);
  const double angle = std::remainder(std::atan2(p.y() - c.y_m, p.x() - c.x_m) - c.yaw_rad,
                                      2 * 3.14159265358979323846);
  return 0.5 * world.robot_config(robot).camera.width_px -
         world.CameraFocalPx(robot) * std::tan(angle);
}

TEST(WorldCamera, FrameIsRgbAtTheConfiguredSize) {
  robot::RobotConfig small = AtrvJr();
  small.camera.width_px = 160;
  small.camera.height_px = 120;
  World world(Room("  r4: [2.0, 2.0, 0]\n"), SimOptions{}, small, 1);
  world.Step(0.5);
  const robot::CameraFrame f = world.RenderCamera("r4", 1);
  EXPECT_EQ(f.rgb.type(), CV_8UC3);
  EXPECT_EQ(f.rgb.cols, 160);
  EXPECT_EQ(f.rgb.rows, 120);
  EXPECT_EQ(f.stamp_ns, 500'000'000);
}

TEST(WorldCamera, BeaconShowsRedAndBlueAtItsProjectedColumn) {
  for (const SimOptions& options : {Ideal(), SimOptions{}}) {
    World world(Room("  r4: [2.0, 1.7, 0]\n"), options, AtrvJr(), 5);
    for (int cam = 0; cam < 2; ++cam) {
      const cv::Mat rgb = world.RenderCamera("r4", cam).rgb;
      const Blob red = Find(rgb, IsRed);
      const Blob blue = Find(rgb, IsBlue);
      const double expected = ProjectColumn(world, "r4", cam, {5.95, 2.0});
      ASSERT_GT(red.count, 100) << "camera " << cam;
      ASSERT_GT(blue.count, 100) << "camera " << cam;
      EXPECT_NEAR(red.mean_x, expected, 3.0) << "camera " << cam;
      EXPECT_NEAR(blue.mean_x, expected, 3.0) << "camera " << cam;
      EXPECT_NEAR(0.5 * (red.mean_y + blue.mean_y), 120.0, 3.0);  // centre height = camera height
    }
  }
}

TEST(WorldCamera, PanningMovesTheBeaconAcrossTheImage) {
  World world(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  world.SetPan("r4", 0, 0.3);  // look left: the beacon moves right in the image
  world.Step(1.0);
  const Blob red = Find(world.RenderCamera("r4", 0).rgb, IsRed);
  ASSERT_GT(red.count, 50);
  EXPECT_NEAR(red.mean_x, ProjectColumn(world, "r4", 0, {5.95, 2.0}), 3.0);
  EXPECT_GT(red.mean_x, 220);
  world.SetPan("r4", 0, 2.5);  // looking back west: no beacon
  world.Step(2.0);
  EXPECT_EQ(Find(world.RenderCamera("r4", 0).rgb, IsRed).count, 0);
}

TEST(WorldCamera, CoverIsYellowWhereItIsAndTheBeaconIsNot) {
  World world(Room("  r4: [2.0, 2.0, 0]\n", "cover:\n  - [[4.0, 2.5], [4.0, 3.5]]\n"), Ideal(), AtrvJr(), 1);
  const cv::Mat rgb = world.RenderCamera("r4", 0).rgb;
  const double left_end = ProjectColumn(world, "r4", 0, {4.0, 2.5});
  ASSERT_GT(left_end, 40);
  const int inside = static_cast<int>(left_end) - 20;  // on the cover
  const int outside = static_cast<int>(left_end) + 20;
  EXPECT_TRUE(IsYellow(rgb.at<cv::Vec3b>(120, inside)));
  EXPECT_FALSE(IsYellow(rgb.at<cv::Vec3b>(120, outside)));
  EXPECT_TRUE(IsYellow(rgb.at<cv::Vec3b>(rgb.rows * 3 / 4, inside)));  // from the floor up
  EXPECT_GT(Find(rgb, IsRed).count, 100);  // beacon not hidden by it
  EXPECT_EQ(Find(rgb, IsYellow).count > 0, true);
}

TEST(WorldCamera, CoverHidesTheBeaconBehindIt) {
  World world(Room("  r4: [2.0, 2.0, 0]\n", "cover:\n  - [[4.0, 1.0], [4.0, 3.0]]\n"), Ideal(), AtrvJr(), 1);
  const cv::Mat rgb = world.RenderCamera("r4", 0).rgb;
  EXPECT_EQ(Find(rgb, IsRed).count, 0);
  EXPECT_GT(Find(rgb, IsYellow).count, rgb.rows * rgb.cols / 10);
}

TEST(WorldCamera, RobotsSeeEachOther) {
  World world(Room("  r4: [1.0, 2.0, 0]\n  r5: [3.0, 2.0, 180]\n"), Ideal(), AtrvJr(), 1);
  for (const char* robot : {"r4", "r5"}) {
    const cv::Mat rgb = world.RenderCamera(robot, 0).rgb;
    const Blob dark = Find(rgb, IsDark);
    const std::string other = std::string(robot) == "r4" ? "r5" : "r4";
    const Eigen::Vector2d at = world.Truth(other).pose.position();
    ASSERT_GT(dark.count, 2000) << robot;
    EXPECT_NEAR(dark.mean_x, ProjectColumn(world, robot, 0, at), 4.0) << robot;
  }
  // Without the companion, the same view has no dark body in it.
  World alone(Room("  r4: [1.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 1);
  EXPECT_EQ(Find(alone.RenderCamera("r4", 0).rgb, IsDark).count, 0);
}

TEST(WorldCamera, IntrudersAppearAndMove) {
  World world(Room("  r4: [1.0, 2.0, 0]\n",
                   "cover: []\nintruders:\n  - {path: [[4.0, 1.0], [4.0, 3.0]], speed: 0.5, "
                   "start_s: 1}\n"),
              Ideal(), AtrvJr(), 1);
  const Blob before = Find(world.RenderCamera("r4", 0).rgb, IsGreen);
  world.Step(2.0);
  const Blob after = Find(world.RenderCamera("r4", 0).rgb, IsGreen);
  ASSERT_GT(before.count, 100);
  ASSERT_GT(after.count, 100);
  EXPECT_NEAR(before.mean_x, ProjectColumn(world, "r4", 0, {4.0, 1.0}), 4.0);
  EXPECT_NEAR(after.mean_x, ProjectColumn(world, "r4", 0, {4.0, 1.5}), 4.0);
  EXPECT_NEAR(world.IntruderPositions()[0].y(), 1.5, 1e-9);
}

TEST(WorldCamera, NoiseAndLightingVaryButKeepColoursRecognisable) {
  World world(Room("  r4: [2.0, 2.0, 0]\n"), SimOptions{}, AtrvJr(), 9);
  const cv::Mat a = world.RenderCamera("r4", 0).rgb;
  const cv::Mat b = world.RenderCamera("r4", 0).rgb;
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0.0);     // fresh noise every frame
  EXPECT_LT(cv::norm(a, b, cv::NORM_INF), 60.0);   // but only noise
  World ideal(Room("  r4: [2.0, 2.0, 0]\n"), Ideal(), AtrvJr(), 9);
  const cv::Mat clean = ideal.RenderCamera("r4", 0).rgb;
  EXPECT_EQ(cv::norm(clean, ideal.RenderCamera("r4", 0).rgb, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace overwatch::sim
