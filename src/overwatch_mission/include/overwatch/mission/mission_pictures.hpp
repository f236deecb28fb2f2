#pragma once
// The pictures of a run, in its out dir:
//   arena.png                              the map with every robot's track coloured by state
//   <robot>_cam<c>_{image,yellow}_<n>.png  (and .ppm) annotated frames at the robot's n-th
//                                          state change (vision::WriteDebugImage naming)
// Only frames the runner already rendered for the behaviors are used, so writing pictures never
// changes a run.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "overwatch/core/behavior/behavior_io.hpp"
#include "overwatch/mission/mission_metrics.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::mission {

class MissionPictures {
 public:
  // Creates out_dir if needed; throws std::runtime_error naming it when that fails.
  // write_frames false: only the map (the frames are ~1 MB each, with the seed's ASCII PPM).
  MissionPictures(std::string out_dir, const sim::Arena& arena, bool write_frames = true);

  // At a state change of `robot` (from -> to at t_s): annotated copies of its latest frames,
  // with a caption (cameras that never delivered a frame are skipped). Does nothing when
  // write_frames is false. Throws std::runtime_error naming a file it cannot write.
  void OnStateChange(double t_s, const std::string& robot, behavior::State from,
                     behavior::State to,
                     const std::array<std::optional<robot::CameraFrame>,
                                      robot::kNumCameras>& frames);

  // The map with the tracks of `metrics`; returns its path.
  std::string WriteArenaMap(const MissionMetrics& metrics, double endpoint_radius_m);

  const std::vector<std::string>& frame_files() const { return frame_files_; }

 private:
  void WriteAnnotated(const std::string& robot, int camera, int number, const cv::Mat& rgb,
                      const std::string& caption);

  std::string out_dir_;
  const sim::Arena& arena_;
  bool write_frames_;
  std::map<std::string, int> changes_;  // state changes written so far, by robot
  std::vector<std::string> frame_files_;
};

}  // namespace overwatch::mission
