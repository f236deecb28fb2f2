#include "overwatch/nodes/map/map_server_node.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "overwatch/core/map/map_legend.hpp"
#include "overwatch/core/map/map_snapshot.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/dds/topics.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"
#include "overwatch/nodes/map/map_inputs.hpp"

namespace overwatch::nodes {
namespace {

namespace topics = dds::topics;
using dds::QosProfile;
using Clock = std::chrono::steady_clock;

const MapServerOptions& Validated(const MapServerOptions& options) {
  options.Validate();
  return options;
}

}  // namespace

void MapServerOptions::Validate() const {
  map.Validate();
  cover.Validate();
  if (robots.empty() || static_cast<int>(robots.size()) > map.max_robots) {
    throw std::invalid_argument("map server robots: " + std::to_string(robots.size()) +
                                " given, allowed 1 to " + std::to_string(map.max_robots));
  }
  for (const auto& r : robots) {
    if (!topics::IsValidRobotName(r)) {
      throw std::invalid_argument("map server robots: '" + r + "' is not a valid robot name");
    }
  }
  if (publish_period.count() <= 0 || png_period.count() <= 0) {
    throw std::invalid_argument("map server publish/png period: must be > 0");
  }
}

MapServerNode::MapServerNode(const dds::Participant& participant, const MapServerOptions& options)
    : options_(Validated(options)),
      map_(options.map),
      positions_(participant, std::string(topics::kMapPositions), QosProfile::SensorData()),
      grid_(participant, std::string(topics::kMap), QosProfile::Map()),
      cover_(options.cover),
      sightings_(participant, std::string(topics::kMapCover), QosProfile::CoverSightings()),
      segments_(participant, std::string(topics::kMapCoverSegments), QosProfile::Map()),
      next_publish_(Clock::now()),
      next_cover_publish_(Clock::now()),
      next_png_(Clock::now() + options.png_period) {
  for (const std::string& name : options_.robots) {
    Robot r;
    r.name = name;
    r.sonar = std::make_unique<dds::Reader<msgs::SonarRing>>(participant, topics::Sonar(name),
                                                             QosProfile::SensorData());
    r.scan = std::make_unique<dds::Reader<msgs::LaserScan>>(participant, topics::Scan(name),
                                                            QosProfile::SensorData());
    robots_.push_back(std::move(r));
  }
}

void MapServerNode::Count(const std::string& kind, map::ReportOutcome outcome) {
  ++counts_.outcomes[kind + " " + std::string(map::to_string(outcome))];
}

bool MapServerNode::TakeCover() {
  bool fused = false;
  for (const msgs::CoverSighting& m : sightings_.Take()) {
    std::string_view defect = CoverSightingDefect(m);
    if (defect.empty() &&
        std::find(options_.robots.begin(), options_.robots.end(), m.robot) == options_.robots.end()) {
      defect = "robot is not one of the map's";
    }
    if (!defect.empty()) {
      const std::size_t n = ++counts_.outcomes["cover dropped (" + std::string(defect) + ")"];
      if (WarnDue(n - 1, n)) {
        spdlog::warn("dropped a cover sighting on {}: {} ({} so far)", topics::kMapCover, defect, n);
      }
      continue;
    }
    const map::CoverOutcome outcome = cover_.Add(*ToCoverSighting(m));
    ++counts_.outcomes["cover " + std::string(map::to_string(outcome))];
    fused = fused || outcome == map::CoverOutcome::kFused;
  }
  return fused;
}

void MapServerNode::Spin(std::chrono::milliseconds wait) {
  positions_.WaitForData(wait);
  for (const msgs::PositionReport& p : positions_.Take()) {
    const std::optional<map::PositionReport> report = ToMapReport(p);
    if (report) latest_stamp_ns_ = std::max(latest_stamp_ns_, report->stamp_ns);
    Count("position", report ? map_.Add(*report) : map::ReportOutcome::kInvalid);
  }
  for (Robot& r : robots_) {
    for (const msgs::SonarRing& ring : r.sonar->Take()) {
      Count("sonar", map_.Add(ToSonarReport(r.name, ring)));
    }
    for (const msgs::LaserScan& scan : r.scan->Take()) {
      Count("ladar", map_.Add(ToLadarReport(r.name, scan)));
    }
  }
  cover_changed_ = TakeCover() || cover_changed_;
  const auto now = Clock::now();
  if (cover_changed_ && now >= next_cover_publish_) {
    PublishCover();
    next_cover_publish_ = now + options_.publish_period;
  }
  const bool grid_readers = grid_.events().counts().matched > 0;
  if (grid_readers && (now >= next_publish_ || !grid_had_readers_)) {
    PublishGrid();
    next_publish_ = now + options_.publish_period;
  }
  grid_had_readers_ = grid_readers;
  if (!options_.png_path.empty() && now >= next_png_) {
    WriteSnapshot();
    next_png_ = now + options_.png_period;
  }
}

void MapServerNode::PublishGrid() {
  const map::OccupancyGrid& grid = map_.grid();
  std::vector<std::int8_t> data = grid.ToOccupancyData();
  const cv::Mat cells(grid.height(), grid.width(), CV_8SC1, data.data());
  const map::GridOptions& g = grid.options();
  grid_.Write(dds::ToOccupancyGridMsg(cells, static_cast<float>(g.resolution_m),
                                      {g.origin_x_m, g.origin_y_m, 0.0},
                                      dds::MakeHeader(latest_stamp_ns_, "map")));
}

void MapServerNode::PublishCover() {
  segments_.Write(ToCoverSegmentsMsg(cover_.Segments(), latest_stamp_ns_));
  cover_changed_ = false;
}

void MapServerNode::WriteSnapshot() {
  if (options_.png_path.empty()) return;
  const map::SnapshotOptions snapshot;
  char caption[64];
  std::snprintf(caption, sizeof caption, "sim %.1f s", static_cast<double>(latest_stamp_ns_) * 1e-9);
  // Written beside the target and renamed over it: a reader never sees half a PNG.
  const std::string partial = options_.png_path + ".part.png";
  cv::Mat picture = map::RenderSnapshot(map_, snapshot);
  map::DrawCoverSegments(picture, map_.grid(), cover_.Segments(), snapshot.pixels_per_cell);
  map::WriteSnapshotPng(partial, map::AddMapLegend(picture, map_.grid(), map_.tracks(),
                                                   snapshot.pixels_per_cell, caption, true));
  std::error_code ec;
  std::filesystem::rename(partial, options_.png_path, ec);
  if (ec) {
    throw map::SnapshotWriteError("map snapshot " + options_.png_path + ": " + ec.message());
  }
}

}  // namespace overwatch::nodes
