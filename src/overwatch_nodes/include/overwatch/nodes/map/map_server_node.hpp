#pragma once
// overwatch_map_server's node (ARL-MR-589 2.2): position reports (rt/map/position) and sonar
// and LADAR obstacle data (rt/<robot>/sonar, rt/<robot>/scan) from up to five robots fused by
// overwatch::map::SharedMap into a log-odds occupancy grid, published on rt/map with the `map`
// QoS (reliable, transient-local: a late joiner gets the latest grid) and written as a PNG
// snapshot (grid + tracks) periodically and on request. The periodic rt/map sample is made
// only while rt/map has a matched reader (the grid's conversion and a 100s-of-KB reliable
// write every period, for nobody, were half of an idle server's CPU); a reader that matches
// after a time without any gets the current grid at once (the next Spin), then every period.
// Cover (issue 12 §2): robots' sightings on rt/map/cover (the sender must
// be one of `robots`, but need no track) fused by map::CoverFusion; the segments are published on
// rt/map/cover_segments with the `map` QoS when a new sighting was fused, at most once per
// publish_period (the fusion is recomputed for each), and drawn on the snapshot. A sighting the
// wire refuses (nodes/map/cover_wire.hpp) or from another robot is dropped, counted ("cover
// dropped (<why>)") and warned about (1st, 2nd, 4th... time of each why).
//
// Reports are fused in arrival order; obstacle data is placed at the robot's latest position.
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/core/map/cover_fusion.hpp"
#include "overwatch/core/map/shared_map.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"

namespace overwatch::nodes {

struct MapServerOptions {
  std::vector<std::string> robots;        // 1 to map.max_robots names
  map::SharedMapOptions map;
  map::CoverFusionOptions cover;
  std::chrono::milliseconds publish_period{1000};  // wall time between rt/map samples
  std::chrono::milliseconds png_period{10000};     // wall time between snapshots
  std::string png_path;                   // empty: no snapshots
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

// Counts of fused and dropped reports, by kind.
struct MapServerCounts {
  std::map<std::string, std::size_t> outcomes;  // "<kind> <outcome>" -> count
};

class MapServerNode {
 public:
  // participant borrowed. Throws dds errors, std::invalid_argument for invalid options.
  MapServerNode(const dds::Participant& participant, const MapServerOptions& options);

  // One iteration: waits up to `wait` for position data, fuses everything that arrived,
  // publishes and snapshots when due.
  void Spin(std::chrono::milliseconds wait);
  void PublishGrid();
  void PublishCover();
  // Throws map::SnapshotWriteError.
  void WriteSnapshot();

  const map::SharedMap& map() const { return map_; }
  const map::CoverFusion& cover() const { return cover_; }
  const MapServerCounts& counts() const { return counts_; }

 private:
  struct Robot {
    std::string name;
    std::unique_ptr<dds::Reader<msgs::SonarRing>> sonar;
    std::unique_ptr<dds::Reader<msgs::LaserScan>> scan;
  };
  void Count(const std::string& kind, map::ReportOutcome outcome);
  // Fuses the cover sightings that arrived; true if any was fused.
  bool TakeCover();

  MapServerOptions options_;
  map::SharedMap map_;
  dds::Reader<msgs::PositionReport> positions_;
  dds::Writer<msgs::OccupancyGrid> grid_;
  map::CoverFusion cover_;
  dds::Reader<msgs::CoverSighting> sightings_;
  dds::Writer<msgs::CoverSegments> segments_;
  std::vector<Robot> robots_;
  MapServerCounts counts_;
  std::int64_t latest_stamp_ns_ = 0;  // newest position report: the grid's stamp
  std::chrono::steady_clock::time_point next_publish_, next_cover_publish_, next_png_;
  bool cover_changed_ = false;  // fused since the last PublishCover
  bool grid_had_readers_ = false;  // rt/map had a matched reader at the last Spin
};

}  // namespace overwatch::nodes
