// DDS end to end, shared cover at the map server (issue 12 §2): overwatch_map_server (one
// vendor per case) reads cover sightings on rt/map/cover from robots of BOTH vendors (r1 on Fast
// DDS, r2 on Cyclone DDS, r3 on the server's other vendor), sent as three robots would see one
// wall (noisy ends, one end cut), together with malformed samples (NaN, a coordinate of 1e300,
// a robot the map does not have) that it must drop, counted, without crashing. It fuses them
// and publishes the segments on rt/map/cover_segments (transient local): a reader of EACH
// vendor that joins after the last sighting gets the fused wall from the writer's history. The
// snapshot draws it. Domains 72, 73.
#include <opencv2/imgcodecs.hpp>

#include <csignal>
#include <cmath>
#include <limits>

#include "e2e_common.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"

namespace overwatch::nodes::testing {
namespace {

using std::chrono::milliseconds;

// The wall: (2, 3) to (6, 3). Each robot sees it from its own place; r3 only its east half.
map::CoverSighting Seen(const std::string& robot) {
  if (robot == "r1") return {"r1", 1'000'000'000, {2.03, 3.02}, {5.98, 2.97}, false, false, 2.5};
  if (robot == "r2") return {"r2", 1'100'000'000, {1.98, 2.96}, {6.02, 3.05}, false, false, 3.0};
  return {"r3", 1'200'000'000, {4.0, 3.03}, {6.01, 2.99}, true, false, 2.0};
}

// What a broken or hostile sender might put on the topic.
std::vector<msgs::CoverSighting> Malformed() {
  std::vector<msgs::CoverSighting> out(3, ToCoverSightingMsg(Seen("r1")));
  out[0].ax = std::numeric_limits<double>::quiet_NaN();
  out[1].by = 1e300;
  out[2].robot = "r9";  // not one of the map's robots
  return out;
}

struct Sender {
  dds::Participant participant;
  dds::Writer<msgs::CoverSighting> writer;
  Sender(int domain, dds::Vendor vendor)
      : participant(TestParticipant(domain, vendor)),
        writer(participant, std::string(dds::topics::kMapCover), dds::QosProfile::CoverSightings()) {}
};

// The newest set a reader made now gets, from the writer's history only (nothing more is sent).
std::optional<msgs::CoverSegments> LateJoin(const dds::Participant& participant) {
  dds::Reader<msgs::CoverSegments> late(participant, std::string(dds::topics::kMapCoverSegments),
                                        dds::QosProfile::Map());
  std::optional<msgs::CoverSegments> got;
  WaitUntil(
      [&] {
        for (msgs::CoverSegments& m : late.Take()) got = std::move(m);
        return got.has_value();
      },
      milliseconds(10000));
  return got;
}

void ExpectTheWall(const msgs::CoverSegments& m, const std::string& who) {
  SCOPED_TRACE(who);
  const std::vector<map::CoverSegment> segments = ToCoverSegments(m);
  ASSERT_EQ(segments.size(), 1u);
  const map::CoverSegment& s = segments[0];
  EXPECT_NEAR(std::min(s.a.x(), s.b.x()), 2.0, 0.1);
  EXPECT_NEAR(std::max(s.a.x(), s.b.x()), 6.0, 0.1);
  EXPECT_NEAR(s.a.y(), 3.0, 0.1);
  EXPECT_NEAR(s.b.y(), 3.0, 0.1);
  EXPECT_FALSE(s.a_cut || s.b_cut);  // r1 and r2 saw both ends
  EXPECT_EQ(s.robots, (std::vector<std::string>{"r1", "r2", "r3"}));
  EXPECT_EQ(m.header.frame_id, "map");
}

struct Case {
  dds::Vendor server;
  int domain;
};

class E2eMapCover : public ::testing::TestWithParam<Case> {};

TEST_P(E2eMapCover, SightingsOfBothVendorsInFusedSegmentsOutToLateJoinersOfBothVendors) {
  const Case c = GetParam();
  ShmJanitor janitor;
  TempDir dir;
  const std::string png = dir / "map.png";
  Child server({Bin("overwatch_map_server"), "--robots", "r1,r2,r3", "--domain",
                std::to_string(c.domain), "--png", png, "--png-period", "1",
                "--publish-period", "0.2", "--extent", "0,0,10,10"},
               VendorEnv(std::string(to_string(c.server))), dir / "map_server.log");
  Sender fast(c.domain, dds::Vendor::kFastDds), cyclone(c.domain, dds::Vendor::kCycloneDds);
  Sender& r3 = c.server == dds::Vendor::kFastDds ? cyclone : fast;  // across vendors
  ASSERT_TRUE(fast.writer.WaitForReaders(1, milliseconds(15000))) << server.Log();
  ASSERT_TRUE(cyclone.writer.WaitForReaders(1, milliseconds(15000))) << server.Log();
  {
    dds::Reader<msgs::CoverSegments> early(fast.participant,
                                           std::string(dds::topics::kMapCoverSegments),
                                           dds::QosProfile::Map());
    // Best effort: send until a published set has fused all three robots' sightings.
    const bool fused = WaitUntil(
        [&] {
          for (const msgs::CoverSighting& bad : Malformed()) cyclone.writer.Write(bad);
          fast.writer.Write(ToCoverSightingMsg(Seen("r1")));
          cyclone.writer.Write(ToCoverSightingMsg(Seen("r2")));
          r3.writer.Write(ToCoverSightingMsg(Seen("r3")));
          for (const msgs::CoverSegments& m : early.Take()) {
            if (m.segments.size() == 1 && m.segments[0].robots.size() == 3) return true;
          }
          return false;
        },
        milliseconds(15000), milliseconds(100));
    ASSERT_TRUE(fused) << server.Log();
  }
  // A late joiner of each vendor, on a participant made after the last sighting was sent.
  for (const dds::Vendor v : {dds::Vendor::kFastDds, dds::Vendor::kCycloneDds}) {
    const dds::Participant late = TestParticipant(c.domain, v);
    const std::optional<msgs::CoverSegments> got = LateJoin(late);
    ASSERT_TRUE(got) << "the late " << to_string(v) << " joiner got no segments\n" << server.Log();
    ExpectTheWall(*got, "late joiner on " + std::string(to_string(v)));
  }
  ASSERT_TRUE(WaitUntil([&] { return std::filesystem::exists(png); }, milliseconds(5000)));
  server.Signal(SIGTERM);
  EXPECT_EQ(server.WaitExit(milliseconds(10000)), std::optional<int>(0)) << server.Log();
  // Every kind of malformed sample was dropped with a warning and counted.
  const std::string log = server.Log();
  EXPECT_NE(log.find("dropped a cover sighting on rt/map/cover: non-finite value"), std::string::npos) << log;
  EXPECT_NE(log.find("coordinate beyond 10 km"), std::string::npos) << log;
  EXPECT_NE(log.find("robot is not one of the map's"), std::string::npos) << log;
  EXPECT_NE(log.find("cover dropped (non-finite value): "), std::string::npos) << log;
  // The snapshot shows the wall in cover colour (RGB 255, 200, 0 = BGR 0, 200, 255) at (4, 3).
  const cv::Mat bgr = cv::imread(png);
  ASSERT_FALSE(bgr.empty());
  // --extent 0,0,10,10 at 0.05 m, 2 px per cell: 40 px per metre, north up.
  const cv::Vec3b p = bgr.at<cv::Vec3b>(static_cast<int>((10 - 3.0) * 40), static_cast<int>(4.0 * 40));
  EXPECT_EQ(p, cv::Vec3b(0, 200, 255)) << "pixel at the wall's middle";
}

INSTANTIATE_TEST_SUITE_P(Vendors, E2eMapCover,
                         ::testing::Values(Case{dds::Vendor::kFastDds, 72},
                                           Case{dds::Vendor::kCycloneDds, 73}),
                         [](const auto& info) {
                           return "Server" + std::string(to_string(info.param.server));
                         });

}  // namespace
}  // namespace overwatch::nodes::testing
