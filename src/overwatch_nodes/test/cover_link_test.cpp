// CoverLink with real participants of both vendors on loopback (domains 70-71): a robot's
// sightings reach a teammate (not itself), the wire keeps every field, and a late-joining link
// gets the map server's last fused set from the writer's history (transient local).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "overwatch/dds/topics.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/nodes/behavior/cover_link.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"

namespace overwatch::nodes {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

struct Case {
  dds::Vendor sender;
  dds::Vendor receiver;
  int domain;
};

dds::Participant MakeParticipant(int domain, dds::Vendor vendor) {
  dds::ParticipantOptions o;
  o.vendor = vendor;
  o.domain_id = domain;
  o.name = "cover_link_test";
  return dds::Participant(o);
}

map::CoverSighting Sighting(const std::string& robot, double x) {
  return {robot, 1'500'000'123, {x, 1.0}, {x + 2.0, 1.5}, true, false, 3.25};
}

// Keeps publishing (best effort) until `link` got something from a teammate or 10 s passed.
std::vector<map::CoverSighting> Exchange(CoverLink& from, CoverLink& self, CoverLink& to) {
  const auto deadline = steady_clock::now() + std::chrono::seconds(10);
  while (steady_clock::now() < deadline) {
    from.Publish({Sighting("r1", 4.0)});
    self.Publish({Sighting("r2", 9.0)});  // its own: never handed back to r2
    to.reader().WaitForData(milliseconds(100));
    std::vector<map::CoverSighting> got = to.TakeOthers();
    if (!got.empty()) return got;
  }
  return {};
}

class CoverLinkTest : public ::testing::TestWithParam<Case> {};

TEST_P(CoverLinkTest, TeammatesGetSightingsAndALateJoinerGetsTheFusedSet) {
  const Case c = GetParam();
  const dds::Participant sender = MakeParticipant(c.domain, c.sender);
  const dds::Participant receiver = MakeParticipant(c.domain, c.receiver);
  CoverLink r1(sender, "r1");
  CoverLink r2(receiver, "r2");
  ASSERT_TRUE(r1.writer().WaitForReaders(2, milliseconds(10000)));  // its own and r2's
  const std::vector<map::CoverSighting> got = Exchange(r1, r2, r2);
  ASSERT_FALSE(got.empty());
  for (const map::CoverSighting& s : got) {
    EXPECT_EQ(s.robot, "r1");
    EXPECT_EQ(s.stamp_ns, 1'500'000'123);
    EXPECT_EQ(s.a, Eigen::Vector2d(4.0, 1.0));
    EXPECT_EQ(s.b, Eigen::Vector2d(6.0, 1.5));
    EXPECT_TRUE(s.a_cut);
    EXPECT_FALSE(s.b_cut);
    EXPECT_EQ(s.range_m, 3.25);
  }

  EXPECT_GT(r2.counts().received, 0u);

  // A defective sample from the wire is dropped and counted by reason, never handed out.
  {
    msgs::CoverSighting nan = ToCoverSightingMsg(Sighting("r1", 4.0));
    nan.ay = std::nan("");
    dds::Writer<msgs::CoverSighting> raw(sender, std::string(dds::topics::kMapCover),
                                         dds::QosProfile::CoverSightings());
    const auto until = steady_clock::now() + std::chrono::seconds(10);
    while (r2.counts().defective() == 0 && steady_clock::now() < until) {
      raw.Write(nan);
      r2.reader().WaitForData(milliseconds(100));
      for (const map::CoverSighting& s : r2.TakeOthers()) EXPECT_TRUE(std::isfinite(s.a.y()));
    }
    EXPECT_GT(r2.counts().defects.at("non-finite value"), 0u);
  }

  // The map server's writer (on the sender's vendor) publishes once; a link made afterwards on
  // the other vendor still gets it.
  map::CoverSegment segment;
  segment.a = {1, 2};
  segment.b = {4, 2};
  segment.b_cut = true;
  segment.sigma_m = 0.04;
  segment.sightings = 7;
  segment.robots = {"r1", "r3"};
  dds::Writer<msgs::CoverSegments> server(sender, std::string(dds::topics::kMapCoverSegments),
                                          dds::QosProfile::Map());
  server.Write(ToCoverSegmentsMsg({segment}, 42));
  CoverLink late(receiver, "r3");
  std::optional<std::vector<map::CoverSegment>> fused;
  const auto deadline = steady_clock::now() + std::chrono::seconds(10);
  while (!fused && steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(20));  // polling a condition with a deadline
    fused = late.TakeSegments();
  }
  ASSERT_TRUE(fused);
  ASSERT_EQ(fused->size(), 1u);
  EXPECT_EQ((*fused)[0].a, segment.a);
  EXPECT_EQ((*fused)[0].b, segment.b);
  EXPECT_TRUE((*fused)[0].b_cut);
  EXPECT_EQ((*fused)[0].sightings, 7);
  EXPECT_EQ((*fused)[0].robots, segment.robots);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, CoverLinkTest,
                         ::testing::Values(Case{dds::Vendor::kFastDds, dds::Vendor::kCycloneDds, 70},
                                           Case{dds::Vendor::kCycloneDds, dds::Vendor::kFastDds, 71}));

TEST(CoverWire, DefectiveSightingsFromTheWireAreRefusedWithTheReason) {
  const msgs::CoverSighting good = ToCoverSightingMsg(Sighting("r1", 0));
  ASSERT_TRUE(ToCoverSighting(good));
  EXPECT_EQ(CoverSightingDefect(good), "");
  struct Bad {
    const char* why;
    msgs::CoverSighting m;
  };
  std::vector<Bad> bad(7, Bad{"", good});
  bad[0] = {"range not > 0", good};
  bad[0].m.range = 0;
  bad[1] = {"non-finite value", good};
  bad[1].m.ax = std::nan("");
  bad[2] = {"non-finite value", good};
  bad[2].m.range = INFINITY;
  bad[3] = {"coordinate beyond 10 km", good};
  bad[3].m.by = 1e300;
  bad[4] = {"coordinate beyond 10 km", good};
  bad[4].m.bx = -10000.5;
  bad[5] = {"robot is not a robot name", good};
  bad[5].m.robot = "";
  bad[6] = {"robot is not a robot name", good};
  bad[6].m.robot = "R1; rm";
  for (const Bad& b : bad) {
    EXPECT_EQ(CoverSightingDefect(b.m), b.why);
    EXPECT_FALSE(ToCoverSighting(b.m)) << b.why;
  }
}

TEST(CoverWire, WarningsAreDueAtPowersOfTwo) {
  std::vector<std::uint64_t> due;
  for (std::uint64_t n = 1; n <= 20; ++n) {
    if (WarnDue(n - 1, n)) due.push_back(n);
  }
  EXPECT_EQ(due, (std::vector<std::uint64_t>{1, 2, 4, 8, 16}));
  EXPECT_TRUE(WarnDue(5, 9));    // 8 passed in one step
  EXPECT_FALSE(WarnDue(9, 15));  // none between
  EXPECT_FALSE(WarnDue(3, 3));
}

TEST(CoverWire, SegmentsWithBadNumbersAreLeftOut) {
  map::CoverSegment s;
  s.a = {1, 2};
  s.b = {4, 2};
  msgs::CoverSegments m = ToCoverSegmentsMsg({s, s, s}, 0);
  m.segments[1].ay = std::nan("");
  m.segments[2].sigma = INFINITY;
  EXPECT_EQ(ToCoverSegments(m).size(), 1u);
}

}  // namespace
}  // namespace overwatch::nodes
