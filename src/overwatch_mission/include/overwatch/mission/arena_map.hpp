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

// Colour of a track segment by state, RGB.
cv::Scalar StateColor(behavior::State state);

// CV_8UC3 RGB. Room floor and walls, obstacles grey, cover yellow, the beacon as its red/blue
// squares with the endpoint circle, intruder paths dashed magenta, each track coloured by state
// with its start (hollow) and end (filled) labelled, collisions as black crosses, and a legend
// on the right.
cv::Mat RenderArenaMap(const sim::Arena& arena, const std::vector<RobotTrack>& tracks,
                       const std::vector<Collision>& collisions = {},
                       const ArenaMapOptions& options = {});

}  // namespace overwatch::mission
