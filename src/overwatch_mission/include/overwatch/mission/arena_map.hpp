#pragma once
// The arena seen from above with the robots' tracks: the picture a person looks at first after
// a run. Pure drawing; MissionPictures writes it.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/mission/mission_metrics.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::mission {

struct RobotTrack {
  std::string name;
  std::vector<TrackPoint> points;  // time order
};

struct ArenaMapOptions {
  int longest_side_px = 800;       // the room's longer side; [100, 8000]
  int margin_px = 24;
  int legend_width_px = 250;
  double endpoint_radius_m = 1.5;  // drawn as a circle around the beacon
};

// CV_8UC3 RGB. Room floor and walls, obstacles grey, cover yellow, the beacon as its red/blue
// squares with the endpoint circle, intruder paths dashed magenta, collisions as black crosses,
// and a legend on the right. Each robot's track is drawn in its own colour, the map server's
// palette (map::TrackColour(index), index = position in `tracks`), so that arena.png and
// map.png agree; the state shows in the line: START thin, BOUND FORWARD thick (a dot where a
// bound began), WATCH a square where it began, END dashed. Start (ring) and end (dot) labelled.
// The legend names every robot next to a swatch of its colour (LegendSwatch).
// Centre of the colour swatch of robot `index` in RenderArenaMap's legend, image pixels.
cv::Point LegendSwatch(const sim::Arena& arena, const ArenaMapOptions& options, std::size_t index);

cv::Mat RenderArenaMap(const sim::Arena& arena, const std::vector<RobotTrack>& tracks,
                       const std::vector<Collision>& collisions = {},
                       const ArenaMapOptions& options = {});

}  // namespace overwatch::mission
