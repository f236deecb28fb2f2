#pragma once
// Inverse sensor models: which grid cells one sonar ring or one LADAR scan saw free and which it
// saw occupied. Pure functions of the grid geometry; they do not change the grid (apply the
// result with OccupancyGrid::Update).
#include <opencv2/core.hpp>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/robot/pose.hpp"
#include "overwatch/core/map/occupancy_grid.hpp"
#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::map {

// Cells touched by one observation: masks (CV_8UC1, 0 / 255) over roi, a rectangle of grid cells
// inside the grid. Empty roi: the observation saw nothing inside the grid.
struct Footprint {
  cv::Rect roi;
  cv::Mat free;
  cv::Mat hit;
  bool empty() const { return roi.empty(); }
};

struct SonarModel {
  robot::SonarLayout layout;   // the ring's transducers and their full cone (beam_width_rad)
  sonar::SonarOptions ranges;  // what counts as an echo (min/max range)
  // The model of a robot's ring: its layout, echoes within the layout's range limits.
  static SonarModel Of(const robot::SonarLayout& layout);
  // Throws std::invalid_argument naming the field: ranges as SonarOptions::Validate,
  // layout.beam_width_rad in (0, pi).
  void Validate() const;
};

// Sonar cones for a ring taken at robot_pose (world), transducers at model.layout.
// Per sonar: an echo (sonar::IsEcho) marks the cone free up to one cell short of the range and
// the arc at the range occupied; a reading at or over max range, or +inf, is "no echo" and marks
// the cone free out to max range; NaN, <= 0 or below min range says nothing. Precondition:
// model.Validate() passes and robot_pose is finite.
Footprint SonarRingFootprint(const OccupancyGrid& grid, const Pose2D& robot_pose,
                             const robot::SonarRing& ring, const SonarModel& model);

// LADAR rays (OpenCV line rasterisation) for a scan taken at sensor_pose (world; the scan's
// angles are CCW from the sensor's x axis). A range in (0, range_max_m) marks the cells along
// the ray free and its end cell occupied; +inf or >= range_max_m is "no return" and marks the
// ray free out to range_max_m; NaN or <= 0 says nothing. Precondition: sensor_pose is finite
// and ValidScan(scan).
Footprint LadarScanFootprint(const OccupancyGrid& grid, const Pose2D& sensor_pose,
                             const robot::LadarScan& scan);

inline constexpr double kMaxLadarRangeM = 1000.0;

// True when the scan meets LadarScanFootprint's preconditions: range_max_m in
// (0, kMaxLadarRangeM], angle_min_rad and angle_increment_rad finite.
bool ValidScan(const robot::LadarScan& scan);

}  // namespace overwatch::map
