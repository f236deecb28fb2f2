#include "overwatch/mission/mission_pictures.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "overwatch/core/vision/debug_image.hpp"
#include "overwatch/core/vision/wall.hpp"
#include "overwatch/core/vision/waypoint.hpp"
#include "overwatch/mission/arena_map.hpp"

namespace overwatch::mission {
namespace {

// The frame with a caption strip under it (the frame itself is left as the camera gave it).
cv::Mat Captioned(const cv::Mat& rgb, const std::string& caption) {
  cv::Mat strip(18, rgb.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::putText(strip, caption, {3, 13}, cv::FONT_HERSHEY_SIMPLEX, 0.38,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::Mat out;
  cv::vconcat(rgb, strip, out);
  return out;
}

std::string Caption(double t_s, const std::string& robot, int camera, behavior::State from,
                    behavior::State to) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%s cam%d t=%.2fs %s -> %s", robot.c_str(), camera, t_s,
                std::string(to_string(from)).c_str(), std::string(to_string(to)).c_str());
  return buffer;
}

}  // namespace

MissionPictures::MissionPictures(std::string out_dir, const sim::Arena& arena, bool write_frames)
    : out_dir_(std::move(out_dir)), arena_(arena), write_frames_(write_frames) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir_, ec);
  if (ec || !std::filesystem::is_directory(out_dir_)) {
    throw std::runtime_error(out_dir_ + ": cannot create the out dir: " + ec.message());
  }
}

void MissionPictures::OnStateChange(
    double t_s, const std::string& robot, behavior::State from, behavior::State to,
    const std::array<std::optional<robot::CameraFrame>, robot::kNumCameras>& frames) {
  const int number = ++changes_[robot];
  if (!write_frames_) return;
  for (int c = 0; c < robot::kNumCameras; ++c) {
    if (!frames[c] || frames[c]->rgb.empty()) continue;
    WriteAnnotated(robot, c, number, frames[c]->rgb, Caption(t_s, robot, c, from, to));
  }
}

// PrintImage and PrintYellowImage of the frame, each with the caption under it.
void MissionPictures::WriteAnnotated(const std::string& robot, int camera, int number,
                                     const cv::Mat& rgb, const std::string& caption) {
  const double centre_x = rgb.cols / 2.0;
  const vision::WayPointEstimate beacon = vision::FindWayPoint(rgb);
  vision::WallSearch search;
  search.waypoint_x = beacon.found() ? beacon.centroid.x : centre_x;
  const vision::WallEstimate wall = vision::FindNearestWall(rgb, search);
  const cv::Mat image =
      vision::RenderWayPointImage(rgb, beacon.centroid, beacon.best_bin, centre_x);
  const cv::Mat yellow = vision::RenderYellowImage(rgb, wall.wall_x, static_cast<int>(centre_x),
                                                   search.lo_x, rgb.cols - 1);
  for (const auto& [kind, picture] : {std::pair{"image", image}, std::pair{"yellow", yellow}}) {
    const auto written = vision::WriteDebugImage(
        out_dir_, vision::DebugImageName{robot, camera, number, kind}, Captioned(picture, caption));
    frame_files_.insert(frame_files_.end(), written.begin(), written.end());
  }
}

std::string MissionPictures::WriteArenaMap(const MissionMetrics& metrics,
                                           double endpoint_radius_m) {
  std::vector<RobotTrack> tracks;
  for (const auto& start : arena_.robots) {
    tracks.push_back(RobotTrack{start.name, metrics.robot(start.name).track});
  }
  ArenaMapOptions options;
  options.endpoint_radius_m = endpoint_radius_m;
  cv::Mat bgr;
  cv::cvtColor(RenderArenaMap(arena_, tracks, metrics.collisions(), options), bgr, cv::COLOR_RGB2BGR);
  const std::string path = (std::filesystem::path(out_dir_) / "arena.png").string();
  if (!cv::imwrite(path, bgr)) throw std::runtime_error(path + ": cannot write the arena map");
  return path;
}

}  // namespace overwatch::mission
