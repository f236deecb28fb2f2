#pragma once
// Cover sightings shared by the team (issue 12 §2). Every robot turns the yellow pieces its
// cameras see into map::CoverSighting (map frame = its odometry frame, which starts in the arena
// frame; see map/cover_fusion.hpp), sends them to the team, and fuses its own and its teammates'
// sightings into cover segments the mover may choose its next cover from (BoundForward).
// Sources of sightings: the mover's cover scan, and a watcher's still frames (each camera at most
// once per kWatchPeriodS): a watcher that sees cover ahead thus helps the mover.
// Off (BehaviorOptions::share_cover false): nothing is sent, received sightings are ignored and
// segments() stays empty, so the behavior is the one of a team that shares nothing.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/cover_sighting.hpp"
#include "overwatch/core/behavior/world_model.hpp"
#include "overwatch/core/map/cover_fusion.hpp"

namespace overwatch::behavior {

// The cover pieces in a recorded frame, searched around the column where the beacon is (or the
// endpoint estimate falls; the image centre without one).
std::vector<CoverPiece> PiecesInFrame(const FrameRecord& frame, const WorldModel& world,
                                      const robot::CameraConfig& calibration);

// A piece seen from `camera` as a sighting: ends as seen (near_end -> a), range from the camera
// to the nearest point of the piece.
map::CoverSighting ToSighting(const CoverPiece& piece, const CameraPose& camera,
                              const std::string& robot, std::int64_t stamp_ns);

class TeamCover {
 public:
  static constexpr double kWatchPeriodS = 2.0;  // a still scene changes little faster than that

  explicit TeamCover(const BehaviorOptions& options);

  bool enabled() const { return enabled_; }
  // Teammates' sightings (Inputs::cover_inbox); invalid ones are dropped by the fusion.
  void Receive(const std::vector<map::CoverSighting>& sightings);
  // This robot's pieces of one frame: fused and queued for sending.
  void Own(const std::vector<CoverPiece>& pieces, const FrameRecord& frame);
  // A watcher's tick: fresh frames of a still robot, each camera at most once per kWatchPeriodS.
  void Watch(const WorldModel& world, const robot::CameraConfig& calibration);
  // Sightings queued since the last call (Outputs::cover_outbox).
  std::vector<map::CoverSighting> TakeOutbox();
  // The team's fused segments (own sightings included); empty when off.
  const std::vector<map::CoverSegment>& segments() const { return fusion_.Segments(); }

 private:
  bool enabled_;
  std::string robot_;
  map::CoverFusion fusion_;
  std::vector<map::CoverSighting> outbox_;
  std::array<std::optional<std::int64_t>, robot::kNumCameras> last_watch_ns_{};
};

}  // namespace overwatch::behavior
