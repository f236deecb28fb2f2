#include "overwatch/mission/arena_map.hpp"

#include <gtest/gtest.h>

#include <string>

#include "overwatch/core/map/map_snapshot.hpp"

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

cv::Scalar Robot(std::size_t index) {
  const cv::Vec3b c = map::TrackColour(index);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

bool Exact(const cv::Vec3b& px, const cv::Scalar& color) {
  return px[0] == color[0] && px[1] == color[1] && px[2] == color[2];
}

TEST(ArenaMap, DrawsCoverAndTracksInTheRobotsColours) {
  const auto arena = sim::ParseArenaText(kRoom, "room.yaml");
  RobotTrack r4{"r4", {}};
  RobotTrack r5{"r5", {}};
  for (int i = 0; i <= 40; ++i) {
    const double x = 1.0 + 0.1 * i;
    r4.points.push_back({i * 0.3, Pose2D{x, 2.0, 0}, i < 20 ? State::kBoundForward : State::kEnd, 0.3});
    r5.points.push_back({i * 0.3, Pose2D{x, 3.0, 0}, State::kBoundForward, 0.3});
  }
  const cv::Mat img = RenderArenaMap(arena, {r4, r5});
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_GT(img.cols, 800);  // room plus legend
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(5.0, 1.0)), {235, 195, 0})) << "cover is yellow";
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(1.5, 2.0)), Robot(0))) << "r4 bounds in its colour";
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(1.5, 3.0)), Robot(1))) << "r5 bounds in its colour";
  EXPECT_FALSE(Near(map::TrackColour(0), Robot(1)));
  // END is dashed: along r4's END part some pixels are its colour and some plain floor.
  int on = 0, off = 0;
  for (double x = 3.2; x < 4.9; x += 0.01) {
    const cv::Vec3b px = img.at<cv::Vec3b>(Px(x, 2.0));
    on += Near(px, Robot(0));
    off += Near(px, {246, 244, 238});
  }
  EXPECT_GT(on, 20);
  EXPECT_GT(off, 20);
  EXPECT_TRUE(Near(img.at<cv::Vec3b>(Px(7.0, 4.0)), {246, 244, 238})) << "plain floor";
}

// The legend names every robot next to a swatch of exactly its track colour; five robots fit.
TEST(ArenaMap, LegendNamesEveryRobotInItsColour) {
  const auto arena = sim::ParseArenaText(kRoom, "room.yaml");
  std::vector<RobotTrack> tracks;
  for (int i = 0; i < 5; ++i) {
    RobotTrack t{"r" + std::to_string(i + 4), {}};
    t.points.push_back({0.0, Pose2D{1.0, 0.5 + 0.8 * i, 0}, State::kStart, 0.0});
    tracks.push_back(t);
  }
  const cv::Mat img = RenderArenaMap(arena, tracks);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const cv::Point at = LegendSwatch(arena, {}, i);
    ASSERT_LT(at.y + 8, img.rows) << "robot " << i << "'s row is inside the picture";
    EXPECT_TRUE(Exact(img.at<cv::Vec3b>(at), Robot(i))) << "swatch of " << tracks[i].name;
    int ink = 0;  // the name is written to the right of the swatch
    for (int x = at.x + 20; x < at.x + 90; ++x) {
      for (int y = at.y - 7; y <= at.y + 5; ++y) ink += img.at<cv::Vec3b>(y, x)[0] < 100;
    }
    EXPECT_GT(ink, 20) << "label of " << tracks[i].name;
  }
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) EXPECT_FALSE(Near(map::TrackColour(i), Robot(j)));
  }
}

TEST(ArenaMap, MarksCollisions) {
  const auto arena = sim::ParseArenaText(kRoom, "room.yaml");
  const cv::Mat plain = RenderArenaMap(arena, {});
  const cv::Mat marked = RenderArenaMap(arena, {}, {Collision{3.0, "r4", Pose2D{7.0, 4.0, 0}}});
  EXPECT_TRUE(Near(plain.at<cv::Vec3b>(Px(7.0, 4.0)), {246, 244, 238}));
  EXPECT_TRUE(Near(marked.at<cv::Vec3b>(Px(7.0, 4.0)), {20, 20, 20}));
}

}  // namespace
}  // namespace overwatch::mission
