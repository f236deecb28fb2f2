#include "overwatch/core/behavior/cover_sighting.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.hpp"
#include "robot_fixture.hpp"

namespace overwatch::behavior {
namespace {

using testing::RenderScene;
using testing::TestScene;

double DistanceToLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d w = p - a;
  return std::abs(d.x() * w.y() - d.y() * w.x());
}

TEST(CoverSighting, WallAlongTheLineOfSightBecomesAFloorSegment) {
  // A 1.2 m wall 0.8 m right of the path, 3 to 4.2 m ahead; the beacon far ahead.
  TestScene scene;
  scene.walls.push_back({{3.0, -0.8}, {4.2, -0.8}, true});
  CameraPose pose;
  const robot::CameraConfig calibration = AtrvJrConfig().camera;
  const cv::Mat frame = RenderScene(scene, pose, calibration);
  const auto pieces = FindCoverPieces(frame, pose, calibration, 160.0);
  ASSERT_EQ(pieces.size(), 1u);
  const CoverPiece& p = pieces[0];
  EXPECT_NEAR(p.near_end.x(), 4.2, 0.15);  // the end nearer the beacon (image centre)
  EXPECT_NEAR(p.near_end.y(), -0.8, 0.06);
  EXPECT_NEAR(p.far_end.x(), 3.0, 0.15);
  EXPECT_NEAR(p.far_end.y(), -0.8, 0.06);
  EXPECT_FALSE(p.near_end_cut);
}

TEST(CoverSighting, WallAcrossTheViewAndInAnotherFrame) {
  // Wall across the view 4 m ahead, left of the beacon; camera at (1, 2) looking along +y.
  TestScene scene;
  scene.walls.push_back({{-0.5, 6.0}, {0.6, 6.0}, true});
  CameraPose pose;
  pose.position = {1.0, 2.0};
  pose.yaw_rad = M_PI / 2;
  const robot::CameraConfig calibration = AtrvJrConfig().camera;
  const cv::Mat frame = RenderScene(scene, pose, calibration);
  const auto pieces = FindCoverPieces(frame, pose, calibration, 200.0);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_LT(DistanceToLine(pieces[0].near_end, {0, 6}, {1, 6}), 0.12);
  EXPECT_LT(DistanceToLine(pieces[0].far_end, {0, 6}, {1, 6}), 0.12);
  EXPECT_NEAR(pieces[0].near_end.x(), 0.6, 0.1);
  EXPECT_NEAR(pieces[0].far_end.x(), -0.5, 0.15);
}

TEST(CoverSighting, OnePiecePerWallOnBothSides) {
  TestScene scene;
  scene.walls.push_back({{4.0, 1.0}, {5.0, 1.0}, true});
  scene.walls.push_back({{4.0, -1.0}, {5.0, -1.0}, true});
  scene.walls.push_back({{6.0, -3.0}, {6.0, -2.0}, false});  // grey: not cover
  CameraPose pose;
  const robot::CameraConfig calibration = AtrvJrConfig().camera;
  const auto pieces =
      FindCoverPieces(RenderScene(scene, pose, calibration), pose, calibration, 160.0);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_NEAR(std::abs(pieces[0].near_end.y()), 1.0, 0.08);
  EXPECT_NEAR(std::abs(pieces[1].near_end.y()), 1.0, 0.08);
  EXPECT_LT(pieces[0].near_end.y() * pieces[1].near_end.y(), 0);
}

// Two walls right of the beacon, a near one 3 m ahead and a far one 7 m ahead whose visible part
// begins where the near one ends in the image: one run of yellow columns, two walls. Each is a
// piece of its own; the far one's end next to the near wall is hidden behind it (cut).
TEST(CoverSighting, AWallSeenPastTheEndOfANearerOneIsAPieceOfItsOwn) {
  TestScene scene;
  scene.walls.push_back({{3.0, -0.3}, {3.0, -1.2}, true});
  scene.walls.push_back({{7.0, -1.0}, {7.0, -3.5}, true});
  CameraPose pose;
  const robot::CameraConfig calibration = AtrvJrConfig().camera;
  const auto pieces =
      FindCoverPieces(RenderScene(scene, pose, calibration), pose, calibration, 160.0);
  ASSERT_EQ(pieces.size(), 2u);
  const CoverPiece& near = pieces[0];
  EXPECT_NEAR(near.near_end.x(), 3.0, 0.15);
  EXPECT_NEAR(near.near_end.y(), -0.3, 0.1);
  EXPECT_NEAR(near.far_end.x(), 3.0, 0.15);
  EXPECT_NEAR(near.far_end.y(), -1.2, 0.1);
  EXPECT_FALSE(near.near_end_cut);
  EXPECT_FALSE(near.far_end_cut);  // the far wall behind does not hide it
  const CoverPiece& far = pieces[1];
  EXPECT_NEAR(far.near_end.x(), 7.0, 0.4);
  EXPECT_NEAR(far.far_end.x(), 7.0, 0.4);
  EXPECT_NEAR(far.far_end.y(), -3.5, 0.2);
  EXPECT_TRUE(far.near_end_cut);  // where the near wall covers it
  EXPECT_LT(far.length_m(), 2.6);
}

TEST(CoverSighting, NoYellowNoPieces) {
  TestScene scene;
  scene.walls.push_back({{3.0, -2.0}, {3.0, 2.0}, false});
  CameraPose pose;
  const robot::CameraConfig calibration = AtrvJrConfig().camera;
  EXPECT_TRUE(
      FindCoverPieces(RenderScene(scene, pose, calibration), pose, calibration, 160.0).empty());
}

TEST(CameraGeometry, FloorDepthAndRays) {
  const double f = FocalPx(320, 1.0472);
  EXPECT_NEAR(f, 277.1, 0.1);
  EXPECT_FALSE(FloorDepthBelowRow(119, 240, f, 0.5));  // at the horizon
  EXPECT_NEAR(*FloorDepthBelowRow(239, 240, f, 0.5), 0.5 * f / 120.0, 1e-9);
  CameraPose pose;
  pose.position = {1, 1};
  pose.yaw_rad = M_PI / 2;
  const Eigen::Vector2d p = PointOnRay(pose, 2.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-9);
  EXPECT_NEAR(p.y(), 3.0, 1e-9);
  const CameraPose left = CameraPoseAt(Pose2D{0, 0, 0}, 0, 0.3, AtrvJrConfig().camera);
  EXPECT_NEAR(left.position.x(), 0.25, 1e-9);
  EXPECT_NEAR(left.position.y(), 0.10, 1e-9);
  EXPECT_NEAR(left.yaw_rad, 0.3, 1e-9);
  EXPECT_GT(ColumnAngle(0, 320, 1.0472), 0.5);  // left edge: positive
}

}  // namespace
}  // namespace overwatch::behavior
