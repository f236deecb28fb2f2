// DDS end to end, shared cover at the map server (issue 12 §2): overwatch_map_server (one
// vendor) reads cover sightings on rt/map/cover from a test participant of the other vendor,
// sent as three robots would see one wall (noisy ends, one end cut), fuses them and publishes
// the segments on rt/map/cover_segments (transient local). A reader that joins after the last
// sighting gets the fused wall from the writer's history. The snapshot draws it. Domains 72, 73.
#include <opencv2/imgcodecs.hpp>

#include <csignal>

#include "e2e_common.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

// The wall: (2, 3) to (6, 3). Each robot sees it from its own place; r3 only its east half.
std::vector<map::CoverSighting> Sightings() {
  return {{"r1", 1'000'000'000, {2.03, 3.02}, {5.98, 2.97}, false, false, 2.5},
          {"r2", 1'100'000'000, {1.98, 2.96}, {6.02, 3.05}, false, false, 3.0},
          {"r3", 1'200'000'000, {4.0, 3.03}, {6.01, 2.99}, true, false, 2.0}};
}

struct VendorPair {
  dds::Vendor server;
  dds::Vendor test;
  int domain;
};

class E2eMapCover : public ::testing::TestWithParam<VendorPair> {};

TEST_P(E2eMapCover, SightingsInFusedTransientLocalSegmentsOutToALateJoiner) {
  ShmJanitor janitor;
  TempDir dir;
  const std::string png = dir / "map.png";
  Child server({Bin("overwatch_map_server"), "--robots", "r1,r2,r3", "--domain",
                std::to_string(GetParam().domain), "--png", png, "--png-period", "1",
                "--extent", "0,0,10,10"},
               VendorEnv(std::string(to_string(GetParam().server))), dir / "map_server.log");
  const dds::Participant participant = TestParticipant(GetParam().domain, GetParam().test);
  dds::Writer<msgs::CoverSighting> sightings(participant, std::string(dds::topics::kMapCover),
                                             dds::QosProfile::CoverSightings());
  ASSERT_TRUE(sightings.WaitForReaders(1, milliseconds(15000))) << server.Log();
  {
    dds::Reader<msgs::CoverSegments> early(participant,
                                           std::string(dds::topics::kMapCoverSegments),
                                           dds::QosProfile::Map());
    // Best effort: send the three until a published set has fused all of them.
    const bool fused = WaitUntil(
        [&] {
          for (const map::CoverSighting& s : Sightings()) sightings.Write(ToCoverSightingMsg(s));
          for (const msgs::CoverSegments& m : early.Take()) {
            if (m.segments.size() == 1 && m.segments[0].robots.size() == 3) return true;
          }
          return false;
        },
        milliseconds(15000), milliseconds(100));
    ASSERT_TRUE(fused) << server.Log();
  }
  // Nothing more is sent: a reader made now gets the set only from the writer's history.
  dds::Reader<msgs::CoverSegments> late(participant, std::string(dds::topics::kMapCoverSegments),
                                        dds::QosProfile::Map());
  std::vector<msgs::CoverSegments> got;
  ASSERT_TRUE(WaitUntil(
      [&] {
        for (msgs::CoverSegments& m : late.Take()) got.push_back(std::move(m));
        return !got.empty();
      },
      milliseconds(10000)))
      << "the late joiner got no segments\n" << server.Log();
  const std::vector<map::CoverSegment> segments = ToCoverSegments(got.back());
  ASSERT_EQ(segments.size(), 1u);
  const map::CoverSegment& s = segments[0];
  EXPECT_NEAR(std::min(s.a.x(), s.b.x()), 2.0, 0.1);
  EXPECT_NEAR(std::max(s.a.x(), s.b.x()), 6.0, 0.1);
  EXPECT_NEAR(s.a.y(), 3.0, 0.1);
  EXPECT_NEAR(s.b.y(), 3.0, 0.1);
  EXPECT_FALSE(s.a_cut || s.b_cut);  // r1 and r2 saw both ends
  EXPECT_EQ(s.robots, (std::vector<std::string>{"r1", "r2", "r3"}));
  EXPECT_EQ(got.back().header.frame_id, "map");
  // The snapshot shows it in cover colour (RGB 255, 200, 0 = BGR 0, 200, 255) at (4, 3).
  ASSERT_TRUE(WaitUntil([&] { return std::filesystem::exists(png); }, milliseconds(5000)));
  server.Signal(SIGTERM);
  EXPECT_EQ(server.WaitExit(milliseconds(10000)), std::optional<int>(0)) << server.Log();
  const cv::Mat bgr = cv::imread(png);
  ASSERT_FALSE(bgr.empty());
  // --extent 0,0,10,10 at 0.05 m, 2 px per cell: 40 px per metre, north up.
  const cv::Vec3b p = bgr.at<cv::Vec3b>(static_cast<int>((10 - 3.0) * 40), static_cast<int>(4.0 * 40));
  EXPECT_EQ(p, cv::Vec3b(0, 200, 255)) << "pixel at the wall's middle";
}

INSTANTIATE_TEST_SUITE_P(
    Vendors, E2eMapCover,
    ::testing::Values(VendorPair{dds::Vendor::kFastDds, dds::Vendor::kCycloneDds, 72},
                      VendorPair{dds::Vendor::kCycloneDds, dds::Vendor::kFastDds, 73}),
    [](const auto& info) {
      return "Server" + std::string(to_string(info.param.server)) + "_Test" +
             std::string(to_string(info.param.test));
    });

}  // namespace
}  // namespace overwatch::nodes::testing
