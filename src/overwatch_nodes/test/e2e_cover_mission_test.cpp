// DDS end to end, shared cover in a whole mission (issue 12 §2): the trio (config/arenas/trio.yaml,
// seed 8) through deploy/launch_sim.sh --share-cover on, mixed vendors (r4 Fast DDS, r5 Cyclone
// DDS, r6 Fast DDS). It must still succeed (every robot at END, MISSION_DONE, no collision,
// max_movers 1); rt/map/cover carries every robot's sightings (counted by a plain reader of the
// test's own); the map server's map.png shows fused cover, every cover-coloured pixel of it near
// a true yellow wall of the arena file. The report records share_cover.
// OPT-IN (DISABLED_): a third trio mission is over the CI budget. Run it with
//   build/overwatch_nodes/overwatch_nodes_e2e_test --gtest_also_run_disabled_tests
//     --gtest_filter='E2eCoverMission.*'      (one command line)
// (docs/deployment.md, e2e table). Domain 74.
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

#include "e2e_common.hpp"
#include "e2e_mission.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp(d.dot(p - a) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Distances from every pixel of exactly the cover colour in the map part of map.png (left of the
// key panel) to the nearest yellow wall of the arena. The map server draws the grid of
// `overwatch_world --print-extent` (the room with a 1 m margin) at 0.05 m, 2 px per cell.
std::vector<double> CoverPixelDistances(const std::string& png, const sim::Arena& arena) {
  constexpr double kRes = 0.05;
  constexpr int kPpc = 2;
  const double x0 = -1.0, y0 = -1.0;
  const int width_px = static_cast<int>(std::ceil((arena.size.x() + 2.0) / kRes)) * kPpc;
  const int height_cells = static_cast<int>(std::ceil((arena.size.y() + 2.0) / kRes));
  const cv::Mat bgr = cv::imread(png);
  std::vector<double> out;
  if (bgr.empty()) return out;
  for (int row = 0; row < std::min(bgr.rows, height_cells * kPpc); ++row) {
    for (int col = 0; col < std::min(bgr.cols, width_px); ++col) {
      if (bgr.at<cv::Vec3b>(row, col) != cv::Vec3b(0, 200, 255)) continue;  // kCoverRgb, BGR
      const Eigen::Vector2d p(x0 + (col + 0.5) * kRes / kPpc,
                              y0 + (height_cells - (row + 0.5) / kPpc) * kRes);
      double best = 1e9;
      for (const sim::Segment& wall : arena.cover) {
        best = std::min(best, DistanceToSegment(p, wall.a, wall.b));
      }
      out.push_back(best);
    }
  }
  return out;
}

TEST(E2eCoverMission, DISABLED_TrioSharingCoverWithMixedVendorsSucceeds) {
  TempDir dir;
  ShmJanitor janitor;
  constexpr int kDomain = 74;
  const std::string trio = SourceRoot() + "/config/arenas/trio.yaml";
  const std::vector<std::string> robots{"r4", "r5", "r6"};
  // The test's reader first, on Cyclone DDS (no shared memory of its own to clean up).
  const dds::Participant p = TestParticipant(kDomain, dds::Vendor::kCycloneDds);
  dds::Reader<msgs::CoverSighting> cover(p, std::string(dds::topics::kMapCover),
                                         dds::QosProfile::CoverSightings());
  auto launch = LaunchSim(dir, kDomain, "r4=fastdds,r5=cyclonedds,r6=fastdds",
                          {"--arena", trio, "--seed", "8", "--share-cover", "on"});
  std::map<std::string, int> sightings;  // by robot
  std::size_t defective = 0;
  const bool ended = WaitUntil(
      [&] {
        for (const msgs::CoverSighting& m : cover.Take()) {
          if (CoverSightingDefect(m).empty()) {
            ++sightings[m.robot];
          } else {
            ++defective;
          }
        }
        return launch->Poll().has_value();
      },
      kMissionDeadline, milliseconds(20));
  ASSERT_TRUE(ended) << "mission still running:\n" << launch->Log();
  EXPECT_EQ(launch->WaitExit(milliseconds(0)), std::optional<int>(0)) << launch->Log();

  const nlohmann::json r = Report(dir);
  EXPECT_TRUE(r.at("success").get<bool>()) << r.at("failures").dump();
  EXPECT_EQ(r.at("max_movers").get<int>(), 1);
  EXPECT_EQ(r.at("deployment").at("share_cover"), true);
  for (const std::string& robot : robots) {
    const nlohmann::json& o = r.at("robots").at(robot);
    EXPECT_EQ(o.at("collisions").get<int>(), 0) << robot;
    EXPECT_TRUE(o.at("reached_endpoint").get<bool>()) << robot;
    EXPECT_EQ(r.at("deployment").at("behavior_end").at(robot), "MISSION_DONE") << robot;
    EXPECT_GT(sightings[robot], 0) << robot << " sent no cover sighting";
  }
  EXPECT_EQ(defective, 0u);
  int total = 0;
  for (const auto& [robot, n] : sightings) total += n;

  // Fused cover on the map server's picture, near the true walls: a drawn line is 0.12 m wide,
  // so a pixel of it is within 0.06 m of the fused line (plus 0.025 m of pixel); the rest is the
  // fused line's error. Nothing corrects the senders' odometry drift yet, and docs/mapping.md
  // measured a wall fused 0.45-0.55 m off from it after ~10 m of driving: so every pixel within
  // 0.55 + 0.06 + 0.025 m, with a margin (0.75 m), 95 % within 0.6 m, and the median tight (most
  // segments come from views before much drift). Measured here, seed 8: median 0.063 m, p95
  // 0.563 m, max 0.638 m (docs/deployment.md).
  const sim::Arena arena = sim::LoadArena(trio);
  std::vector<double> d = CoverPixelDistances(dir / "out/map.png", arena);
  ASSERT_GT(d.size(), 100u) << "no fused cover drawn on map.png";
  std::sort(d.begin(), d.end());
  const double median = d[d.size() / 2], p95 = d[d.size() * 95 / 100], worst = d.back();
  EXPECT_LT(median, 0.15);
  EXPECT_LT(p95, 0.6);
  EXPECT_LT(worst, 0.75);
  std::printf("[ figures  ] sim %.1f s, wall %.1f s, max_movers %d; rt/map/cover: %d sightings "
              "(r4 %d, r5 %d, r6 %d); map.png: %zu cover px, distance to the true wall median "
              "%.3f m, p95 %.3f m, max %.3f m\n",
              r.at("sim_time_s").get<double>(), r.at("wall_time_s").get<double>(),
              r.at("max_movers").get<int>(), total, sightings["r4"], sightings["r5"],
              sightings["r6"], d.size(), median, p95, worst);
  ::testing::Test::RecordProperty("cover_sightings", std::to_string(total));
}

}  // namespace
}  // namespace overwatch::nodes::testing
