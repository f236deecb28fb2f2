#include "overwatch/dds/topics.hpp"

#include <stdexcept>

namespace overwatch::dds::topics {

namespace {

std::string RobotTopic(std::string_view robot, std::string_view suffix) {
  if (!IsValidRobotName(robot)) {
    throw std::invalid_argument("robot name \"" + std::string(robot) +
                                "\": must match [a-z][a-z0-9_]*, at most 32 characters");
  }
  return "rt/" + std::string(robot) + "/" + std::string(suffix);
}

std::string CameraTopic(std::string_view robot, CameraSide side, std::string_view suffix) {
  return RobotTopic(robot, "camera/" + std::string(to_string(side)) + "/" + std::string(suffix));
}

}  // namespace

std::string_view to_string(CameraSide side) {
  switch (side) {
    case CameraSide::kLeft: return "left";
    case CameraSide::kRight: return "right";
  }
  return "unknown";
}

bool IsValidRobotName(std::string_view robot) {
  if (robot.empty() || robot.size() > 32 || robot[0] < 'a' || robot[0] > 'z') return false;
  for (char c : robot) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string CmdVel(std::string_view robot) { return RobotTopic(robot, "cmd_vel"); }
std::string CameraImage(std::string_view robot, CameraSide side) {
  return CameraTopic(robot, side, "image_raw");
}
std::string PanTiltCommand(std::string_view robot, CameraSide side) {
  return CameraTopic(robot, side, "pan_tilt/cmd");
}
std::string PanTiltState(std::string_view robot, CameraSide side) {
  return CameraTopic(robot, side, "pan_tilt/state");
}
std::string Sonar(std::string_view robot) { return RobotTopic(robot, "sonar"); }
std::string Compass(std::string_view robot) { return RobotTopic(robot, "compass"); }
std::string Odometry(std::string_view robot) { return RobotTopic(robot, "odom"); }
std::string Scan(std::string_view robot) { return RobotTopic(robot, "scan"); }
std::string Message(std::string_view robot) { return RobotTopic(robot, "message"); }

}  // namespace overwatch::dds::topics
