// The shipped arenas are designed for bounding overwatch: the beacon is visible from every start,
// and the covers lie between the starts and the beacon, off the direct line, a bound apart.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "overwatch/sim/world.hpp"
#include "sim_test_util.hpp"

namespace overwatch::sim {
namespace {

using test::AtrvJr;

const std::string kShippedArenas = OVERWATCH_ARENAS_DIR;

class ShippedArena : public ::testing::TestWithParam<const char*> {
 protected:
  Arena Load() const { return LoadArena(kShippedArenas + "/" + GetParam() + ".yaml"); }
};

Eigen::Vector2d Mid(const Segment& s) { return 0.5 * (s.a + s.b); }

double DistanceToLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d ap = p - a;
  return std::abs(ap.x() * d.y() - ap.y() * d.x());
}

TEST_P(ShippedArena, EveryRobotSeesTheBeaconFromItsStart) {
  const Arena arena = Load();
  World world(arena, SimOptions{}, AtrvJr(), 1);
  for (const RobotStart& r : arena.robots) {
    const cv::Mat rgb = world.RenderCamera(r.name, 0).rgb;
    int red = 0;
    int blue = 0;
    for (int y = 0; y < rgb.rows; ++y) {
      for (int x = 0; x < rgb.cols; ++x) {
        const cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
        red += p[0] > 100 && p[1] < 70 && p[2] < 70;
        blue += p[2] > 100 && p[0] < 70 && p[1] < 90;
      }
    }
    EXPECT_GT(red, 15) << r.name;
    EXPECT_GT(blue, 15) << r.name;
  }
}

TEST_P(ShippedArena, CoversLieBetweenStartAndBeaconOffTheLineABoundApart) {
  const Arena arena = Load();
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  for (const RobotStart& r : arena.robots) start += r.pose.position() / arena.robots.size();
  const Eigen::Vector2d goal = arena.endpoint.at;
  const Eigen::Vector2d axis = (goal - start).normalized();
  std::vector<Segment> covers = arena.cover;
  std::sort(covers.begin(), covers.end(), [&](const Segment& a, const Segment& b) {
    return (Mid(a) - start).dot(axis) < (Mid(b) - start).dot(axis);
  });
  const double length = (goal - start).norm();
  for (std::size_t i = 0; i < covers.size(); ++i) {
    const double along = (Mid(covers[i]) - start).dot(axis);
    EXPECT_GT(along, 1.0) << "cover " << i;
    EXPECT_LT(along, length - 1.0) << "cover " << i;
    for (const Eigen::Vector2d& end : {covers[i].a, covers[i].b}) {
      EXPECT_GT(DistanceToLine(end, start, goal), 0.7) << "cover " << i << " is on the line";
    }
    if (i > 0) {
      const double gap = (Mid(covers[i]) - Mid(covers[i - 1])).norm();
      EXPECT_GE(gap, 2.0) << "covers " << i - 1 << "-" << i;
      EXPECT_LE(gap, 3.5) << "covers " << i - 1 << "-" << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedArena, ::testing::Values("lab", "corridor", "open", "trio", "squad"));

}  // namespace
}  // namespace overwatch::sim
