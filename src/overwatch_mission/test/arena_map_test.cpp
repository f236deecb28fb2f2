#include "overwatch/mission/arena_map.hpp"

#include <gtest/gtest.h>

namespace overwatch::mission {
namespace {

using behavior::State;

const char* const kRoom = R"(
name: room
size: [10.0, 5.0]
endpoint: {at: [9.95, 2.5], facing_deg: 180, width: 0.6, squares: 4}
cover:
  - [[4.0, 1.0], [6.0, 1.0]]
robots:
  r4: [1.0, 2.0, 0]
  r5: [1.0, 3.0, 0]
intruders:
  - {path: [[8.0, 0.5], [8.0, 4.5]], speed: 0.3}
)";

bool Near(const cv::Vec3b& px, const cv::Scalar& color) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(px[c] - color[c]) > 40) return false;
  }
  return true;
}

// Scale of the default options for a 10 m room: 80 px/m, margin 24 px; y is flipped.
cv::Point Px(double x, double y) { return {24 + static_cast<int>(x * 80), 24 + static_cast<int>((5.0 - y) * 80)}; }

TEST(ArenaMap, DrawsCoverAndTracksColouredByState) {
  const auto arena = sim::ParseArenaText(kRoom, "room.yaml");
  RobotTrack track{"r4", {}};
  for (int i = 0; i <= 40; ++i) {
    const double x = 1.0 + 0.1 * i;
    track.points.push_back({i * 0.3, Pose2D{x, 2.0, 0}, i < 20 ? State::kBoundForward : State::kEnd, 0.3});
  }
  const cv::Mat img = RenderArenaMap(arena, {track});
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_GT(img.cols, 800);  // room plus legend
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(5.0, 1.0)), {235, 195, 0})) << "cover is yellow";
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(1.5, 2.0)), StateColor(State::kBoundForward)));
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(4.5, 2.0)), StateColor(State::kEnd)));
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(7.0, 4.0)), {246, 244, 238})) << "plain floor";
}

TEST(ArenaMap, MarksCollisions) {
  const auto arena = sim::ParseArenaText(kRoom, "room.yaml");
  const cv::Mat plain = RenderArenaMap(arena, {});
  const cv::Mat marked = RenderArenaMap(arena, {}, {Collision{3.0, "r4", Pose2D{7.0, 4.0, 0}}});
  EXPECT_TRUE(Near(plain.at<cv::Vec3b>(Px(7.0, 4.0)), {246, 244, 238}));
  EXPECT_TRUE(Near(marked.at<cv::Vec3b>(Px(7.0, 4.0)), {20, 20, 20}));
}

TEST(ArenaMap, StatesHaveDistinctColours) {
  const State all[] = {State::kStart, State::kBoundForward, State::kWatch, State::kEnd};
  for (const State a : all) {
    for (const State b : all) {
      if (a != b) {
        EXPECT_NE(StateColor(a), StateColor(b));
      }
    }
  }
}

}  // namespace
}  // namespace overwatch::mission
