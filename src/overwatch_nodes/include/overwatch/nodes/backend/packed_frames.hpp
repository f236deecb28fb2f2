#pragma once
// An optional second face of a robot backend: camera frames as packed RGB bytes, the layout of
// sensor_msgs/Image rgb8 (rows of 3 x cols bytes, no padding), so that the bridge moves them
// into the message instead of copying them from a cv::Mat. A backend that has its frames as
// bytes anyway (WorldRobot: the world socket's payload) implements it; the bridge falls back
// to robot::Robot::GrabFrame for any other.
#include <cstdint>
#include <vector>

namespace overwatch::nodes {

// A frame's facts; its pixels go to the caller's buffer.
struct PackedFrameInfo {
  std::int64_t stamp_ns = 0;
  double pan_rad = 0;  // the pan angle when the frame was taken
  int rows = 0;
  int cols = 0;
};

class PackedFrameSource {
 public:
  virtual ~PackedFrameSource() = default;
  // As robot::Robot::GrabFrame, the pixels packed into `rgb` (resized to rows * cols * 3; a
  // caller that passes the same vector each time allocates nothing per frame). Throws
  // robot::RobotError when the robot is lost.
  virtual PackedFrameInfo GrabPackedFrame(int camera, std::vector<std::uint8_t>& rgb) = 0;
};

}  // namespace overwatch::nodes
