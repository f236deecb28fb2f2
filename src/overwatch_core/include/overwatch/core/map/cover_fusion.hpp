#pragma once
// Cover shared by the team (issue 12 §2): robots' sightings of yellow walls, in the map frame,
// fused into cover segments. Pure: no clock, no I/O.
//
// Map frame: the arena frame every robot's odometry starts in (REP-103, metres). A sighting is
// placed with the sender's odometry, so it carries the sender's drift; the fusion does not
// correct it (its tolerances absorb a few decimetres).
//
// Contract of CoverFusion::Segments(): a pure function of the SET of sightings held (the order
// of Add calls does not matter). Two sightings belong to one segment when they are linked by a
// chain of pairwise matches; a pair matches when their lines are within max_angle_rad, every
// end of each is within the offset tolerance of the other's line (max_offset_m + 2 (sigma_a +
// sigma_b)) and their extents along the line overlap or leave a gap of at most max_gap_m (less
// than the robot's width: nothing can pass there, so it is one piece of cover either way).
// A segment's line is the weighted total-least-squares line through its sightings' ends, each
// weighted 1 / sigma^2, sigma = base_sigma_m + range_sigma_per_m2 * range^2. An end of the
// segment is the weighted mean of the uncut sighting ends at that extreme; it is cut (the wall
// may go on) when no sighting saw that end uncut, or a cut end reaches beyond it.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace overwatch::map {

struct CoverSighting {
  std::string robot;          // sender, e.g. "r4"; not empty
  std::int64_t stamp_ns = 0;  // sender's clock
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  // the two ends, map frame
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  bool a_cut = false;  // the piece ran into the image border there: the wall goes on
  bool b_cut = false;
  double range_m = 0;  // camera to the nearer point of the piece, > 0
};

struct CoverSegment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  // ends, map frame; a -> b along the line
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  bool a_cut = false;
  bool b_cut = false;
  double sigma_m = 0;          // 1 / sqrt(sum of weights): the fused line's uncertainty
  int sightings = 0;           // how many sightings it was fused from
  std::vector<std::string> robots;  // who saw it, sorted, distinct
  std::int64_t newest_ns = 0;  // newest stamp among them
  double nearest_range_m = 0;  // smallest range_m among them: the best view anyone had of it
  double length_m() const { return (b - a).norm(); }
};

struct CoverFusionOptions {
  // One pixel of range error for the ATRV-Jr's level camera (320 px over 60 deg, 0.50 m high):
  // d^2 / (f h) with f = 277 px, i.e. 0.0072 m per m^2; base = pose error of the sender.
  double base_sigma_m = 0.05;        // (0, 1]
  double range_sigma_per_m2 = 0.0072;  // [0, 1]
  double max_range_m = 8.0;          // sightings farther than this are rejected, (0, 100]
  double max_angle_rad = 0.26;       // 15 deg, (0, 1.57)
  double max_offset_m = 0.15;        // [0, 2]
  double max_gap_m = 0.3;            // [0, 2]
  double min_length_m = 0.1;         // shorter sightings say too little about direction, [0, 5]
  std::size_t max_sightings = 2000;  // oldest (by arrival) dropped beyond this, [1, 100000]
  // Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
  double SigmaM(double range_m) const { return base_sigma_m + range_sigma_per_m2 * range_m * range_m; }
};

enum class CoverOutcome : std::uint8_t { kFused, kInvalid, kTooFar, kTooShort };
std::string_view to_string(CoverOutcome o);

class CoverFusion {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit CoverFusion(const CoverFusionOptions& options = {});

  // kInvalid: empty robot, non-finite ends or range, range <= 0. Never throws.
  CoverOutcome Add(const CoverSighting& sighting);
  // Fused segments, longest first. Recomputed lazily after Add.
  const std::vector<CoverSegment>& Segments() const;
  std::size_t size() const { return sightings_.size(); }

 private:
  const CoverFusionOptions options_;
  std::vector<CoverSighting> sightings_;  // arrival order
  mutable std::vector<CoverSegment> segments_;
  mutable bool dirty_ = false;
};

// What Add would answer for this sighting (kFused: it would be kept).
CoverOutcome Check(const CoverSighting& sighting, const CoverFusionOptions& options);

// The same fusion on a given set (sightings Check rejects are left out), for callers that hold
// sightings themselves.
std::vector<CoverSegment> FuseCover(const std::vector<CoverSighting>& sightings,
                                    const CoverFusionOptions& options);

}  // namespace overwatch::map
