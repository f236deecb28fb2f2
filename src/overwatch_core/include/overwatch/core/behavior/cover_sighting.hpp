#pragma once
// FindNearestWall (ARL-MR-589 3.1.6) turned into floor geometry: every yellow cover piece seen in
// one frame, as a segment on the floor. The cameras are level at a known height and walls stand
// on the floor, so the lowest yellow pixel of a column gives that column's distance. Contiguous
// yellow columns are one piece only while their floor points run on without a jump: a wall seen
// past the end of a nearer one is a piece of its own.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "overwatch/core/behavior/behavior_options.hpp"
#include "overwatch/core/behavior/camera_geometry.hpp"
#include "overwatch/core/vision/wall.hpp"

namespace overwatch::behavior {

// A visible stretch of yellow wall, in the frame of the CameraPose given.
struct CoverPiece {
  Eigen::Vector2d near_end = Eigen::Vector2d::Zero();  // end nearer the beacon in the image
  Eigen::Vector2d far_end = Eigen::Vector2d::Zero();
  // The piece runs into the image border there, or behind a nearer wall: the wall may go on.
  bool near_end_cut = false;
  bool far_end_cut = false;
  int near_x_px = 0;  // columns of the two ends
  int far_x_px = 0;
  double length_m() const { return (far_end - near_end).norm(); }
};

// Searches both sides of beacon_x_px (which may lie outside the image: then only the side that
// is in view) with FindNearestWall, nearest the beacon first, up to max_pieces per side. Pieces
// whose floor line is not visible (closer than the image bottom shows) are skipped.
std::vector<CoverPiece> FindCoverPieces(const cv::Mat& rgb, const CameraPose& camera,
                                        const robot::CameraConfig& calibration, double beacon_x_px,
                                        const vision::WallOptions& options = {},
                                        int max_pieces = 3);

}  // namespace overwatch::behavior
