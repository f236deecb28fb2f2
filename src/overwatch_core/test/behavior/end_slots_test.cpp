#include "overwatch/core/behavior/end_slots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace overwatch::behavior {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBody = 0.4;  // the shipped robot's collision circle

EndGeometry Geometry(std::size_t team, double facing_rad = kPi) {
  return {team, TeamEndpointRadius(1.5, team), kBody, facing_rad, {}};
}

// Distance from the wall the beacon hangs on (the line through it, normal to facing).
double InFrontOfWall(const Eigen::Vector2d& p, const Eigen::Vector2d& beacon, double facing) {
  return (p - beacon).dot(Eigen::Vector2d(std::cos(facing), std::sin(facing)));
}

TEST(EndSlots, RadiusGrowsOnlyBeyondAPair) {
  EXPECT_DOUBLE_EQ(TeamEndpointRadius(1.5, 2), 1.5);
  EXPECT_DOUBLE_EQ(TeamEndpointRadius(1.5, 3), 1.8);
  EXPECT_DOUBLE_EQ(TeamEndpointRadius(1.5, 5), 2.4);
}

// Every team size, several facings: one slot per robot, a body and a gap apart, all inside the
// radius, in front of the wall with room for a body, and reached radially from outside.
TEST(EndSlots, FitWithinTheRadiusABodyApart) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  for (std::size_t team = 3; team <= 5; ++team) {
    for (const double facing : {kPi, 0.0, kPi / 2, -2.0, 0.7}) {
      const EndGeometry g = Geometry(team, facing);
      const std::vector<EndSpot> slots = EndSlots(g);
      ASSERT_EQ(slots.size(), team);
      for (std::size_t i = 0; i < slots.size(); ++i) {
        const Eigen::Vector2d at = slots[i].At(beacon);
        SCOPED_TRACE(::testing::Message()
                     << "team " << team << " facing " << facing << " slot " << i);
        // Reached within MoveToWaypoint's 0.2 m, and still inside the radius.
        EXPECT_LE((at - beacon).norm() + 0.2, g.radius_m - 0.25);
        EXPECT_GE(InFrontOfWall(at, beacon, facing), kBody + kWallGapM - 1e-9);
        EXPECT_GT((slots[i].StagingAt(beacon) - beacon).norm(), (at - beacon).norm() + 0.9);
        for (std::size_t j = i + 1; j < slots.size(); ++j) {
          EXPECT_GE((at - slots[j].At(beacon)).norm(), 2 * kBody + kBodyGapM);
        }
      }
    }
  }
}

// A beacon near a corner (the generated arenas put it 1.2 m from one at the closest): no slot and
// no staging point within a body and kWallGapM of the side wall, on the side the corner is, for
// either side; the other side keeps its full fan. The slots stay a body apart (a team of 3 or 4
// a body and a gap) down to 2 m of wall.
TEST(EndSlots, ACornerNarrowsTheFanOnItsSideOnly) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  const double facing = kPi;  // on the east wall; ccw along the wall is -y
  const Eigen::Vector2d ccw(std::cos(facing + kPi / 2), std::sin(facing + kPi / 2));
  for (std::size_t team = 3; team <= 5; ++team) {
    for (const double room : {1.2, 2.0, 3.0}) {
      for (const bool corner_ccw : {true, false}) {
        EndGeometry g = Geometry(team, facing);
        (corner_ccw ? g.side_room.ccw_m : g.side_room.cw_m) = room;
        const Eigen::Vector2d along = corner_ccw ? ccw : Eigen::Vector2d(-ccw);
        const std::vector<EndSpot> slots = EndSlots(g);
        ASSERT_EQ(slots.size(), team);
        for (std::size_t i = 0; i < slots.size(); ++i) {
          SCOPED_TRACE(::testing::Message() << "team " << team << " room " << room << " ccw "
                                          << corner_ccw << " slot " << i);
          for (const Eigen::Vector2d& p : {slots[i].At(beacon), slots[i].StagingAt(beacon)}) {
            EXPECT_LE((p - beacon).dot(along), room - kBody - kWallGapM + 1e-9);
          }
          EXPECT_GE(InFrontOfWall(slots[i].At(beacon), beacon, facing), kBody + kWallGapM - 1e-9);
          if (room < 2.0) continue;
          for (std::size_t j = i + 1; j < slots.size(); ++j) {
            const double apart = (slots[i].At(beacon) - slots[j].At(beacon)).norm();
            EXPECT_GE(apart, team <= 4 ? 2 * kBody + kBodyGapM : 2 * kBody);
          }
        }
      }
    }
  }
  // Room enough on both sides: the same slots as without a briefed room, bit for bit.
  EndGeometry wide = Geometry(5, facing);
  wide.side_room = {20.0, 20.0};
  const std::vector<EndSpot> a = EndSlots(wide);
  const std::vector<EndSpot> b = EndSlots(Geometry(5, facing));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].angle_rad, b[i].angle_rad);
    EXPECT_EQ(a[i].approach_m, b[i].approach_m);
  }
}

TEST(EndSlots, EndZoneDepthReachesTheOutermostStagingPointsAndABody) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  for (std::size_t team = 3; team <= 5; ++team) {
    const EndGeometry g = Geometry(team);
    const std::vector<EndSpot> slots = EndSlots(g);
    for (const EndSpot& edge : {slots.front(), slots.back()}) {
      EXPECT_NEAR(EndZoneDepth(g.radius_m, kBody),
                  InFrontOfWall(edge.StagingAt(beacon), beacon, g.facing_rad) + kBody, 1e-9);
    }
  }
}

// The slots depend only on the shared geometry: the same for every robot wherever it and its
// teammates are, and symmetric about the facing direction.
TEST(EndSlots, SameForEveryRobot) {
  const EndGeometry g = Geometry(5);
  const std::vector<EndSpot> a = EndSlots(g);
  const std::vector<EndSpot> b = EndSlots(g);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].angle_rad, b[i].angle_rad);
    EXPECT_EQ(a[i].arc_m, b[i].arc_m);
    EXPECT_NEAR(a[i].angle_rad - kPi, -(a[a.size() - 1 - i].angle_rad - kPi), 1e-12);
  }
  // Whatever robot chooses, from wherever: it gets one of these slots.
  const Eigen::Vector2d beacon(15.95, 6.0);
  for (const Eigen::Vector2d& self : {Eigen::Vector2d(12, 3), Eigen::Vector2d(11, 9)}) {
    const EndSpot chosen = ChooseEndSpot(self, beacon, {{13.9, 6.3}, {5, 5}}, g);
    bool found = false;
    for (const EndSpot& s : a)
      found = found || (s.angle_rad == chosen.angle_rad && s.arc_m == chosen.arc_m);
    EXPECT_TRUE(found);
  }
}

// Five robots arriving one after the other from anywhere west of the beacon, each parking
// exactly on its choice: every one gets its own slot, and no approach crosses a parked body.
TEST(EndSlots, FiveArrivalsGetFiveSlotsWithClearApproaches) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  const EndGeometry g = Geometry(5);
  const std::vector<std::vector<Eigen::Vector2d>> orders = {
      {{12, 6}, {12, 6}, {12, 6}, {12, 6}, {12, 6}},
      {{13, 9}, {13, 3}, {12, 6.5}, {13, 8}, {12.5, 4}},
      {{12, 2}, {12, 2}, {12, 10}, {11, 6}, {12, 2}},
  };
  for (const auto& arrivals : orders) {
    std::vector<Eigen::Vector2d> parked;
    for (const Eigen::Vector2d& self : arrivals) {
      const EndSpot spot = ChooseEndSpot(self, beacon, parked, g);
      const Eigen::Vector2d at = spot.At(beacon);
      for (const Eigen::Vector2d& p : parked) {
        EXPECT_GE((p - at).norm(), 2 * kBody + kBodyGapM);
        // The last leg (staging point -> slot) keeps a body clear of every parked robot.
        const Eigen::Vector2d s = spot.StagingAt(beacon);
        const double t = std::clamp((p - s).dot(at - s) / (at - s).squaredNorm(), 0.0, 1.0);
        EXPECT_GE((s + t * (at - s) - p).norm(), 2 * kBody + kBodyGapM);
      }
      parked.push_back(at);
    }
  }
}

// A parked teammate off its slot (stopped short on sonar) leaves the slots it blocks taken: the
// next robot goes elsewhere, and when every slot is blocked it takes the roomiest.
TEST(EndSlots, SlotBlockedByAnOffSlotTeammateIsNotTaken) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  const EndGeometry g = Geometry(3);
  const std::vector<EndSpot> slots = EndSlots(g);
  const Eigen::Vector2d near_middle = slots[1].At(beacon) + Eigen::Vector2d(-0.3, 0.2);
  const EndSpot chosen = ChooseEndSpot({12, 6}, beacon, {near_middle}, g);
  EXPECT_NE(chosen.angle_rad, slots[1].angle_rad);
  // Far-away teammates (watching out in the room, off to the side) do not take slots.
  EXPECT_EQ(ChooseEndSpot({12, 6}, beacon, {{13, 10}}, g).angle_rad, slots[1].angle_rad);
}

// The first to arrive does not park on the sight line of the teammates still coming along the
// beacon's facing direction (squad seeds 2 and 6), though the middle slot is the nearest.
TEST(EndSlots, NoParkingOnTheSightLineOfATeammateStillComing) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  const EndGeometry g = Geometry(5);
  const std::vector<EndSpot> slots = EndSlots(g);
  const EndSpot& middle = slots[2];
  const Eigen::Vector2d self(12.0, 6.0);
  EXPECT_EQ(ChooseEndSpot(self, beacon, {}, g).angle_rad, middle.angle_rad);
  const std::vector<Eigen::Vector2d> coming = {{9.0, 6.2}, {8.0, 5.7}, {6.0, 6.0}, {5.0, 6.4}};
  const EndSpot chosen = ChooseEndSpot(self, beacon, coming, g);
  EXPECT_NE(chosen.angle_rad, middle.angle_rad);
  for (const Eigen::Vector2d& mate : coming) {
    const Eigen::Vector2d at = chosen.At(beacon);
    const Eigen::Vector2d d = beacon - mate;
    const double t = std::clamp((at - mate).dot(d) / d.squaredNorm(), 0.0, 1.0);
    EXPECT_GE((mate + t * d - at).norm(), kBody + 0.3);
  }
}

// The slots left must suit the robots still coming: of two free, the one nearer to this robot
// is left to a teammate still out there when the other is much nearer to that teammate (squad
// seeds 3 and 4: the last robot sat behind a cover wall beside the end zone, and the fourth took
// the inner slot on its side).
TEST(EndSlots, TheSlotNearerToATeammateStillComingIsLeftToIt) {
  const Eigen::Vector2d beacon(15.95, 6.0);
  const EndGeometry g = Geometry(5);
  const std::vector<EndSpot> slots = EndSlots(g);
  const std::size_t north_inner = slots[1].At(beacon).y() > beacon.y() ? 1 : 3;
  const std::size_t south_inner = 4 - north_inner;
  // Parked on the two flanks and the southern inner slot: the middle and the northern inner free.
  std::vector<Eigen::Vector2d> teammates = {slots[0].At(beacon), slots[4].At(beacon),
                                            slots[south_inner].At(beacon)};
  const Eigen::Vector2d self(12.0, 7.2);
  EXPECT_EQ(ChooseEndSpot(self, beacon, teammates, g).angle_rad, slots[2].angle_rad);  // alone
  teammates.push_back({11.5, 3.5});  // still coming, from the south-west
  EXPECT_EQ(ChooseEndSpot(self, beacon, teammates, g).angle_rad, slots[north_inner].angle_rad);
}

}  // namespace
}  // namespace overwatch::behavior
