#include "overwatch/nodes/backend/world_robot.hpp"

namespace overwatch::nodes {

WorldRobot::WorldRobot(const std::string& name, const std::string& socket_path)
    : client_(socket_path) {
  if (client_.robot() != name) {
    throw robot::RobotError("world socket '" + socket_path + "' serves robot '" +
                            client_.robot() + "', not '" + name + "'");
  }
}

std::optional<robot::Stamped<robot::LadarScan>> WorldRobot::ReadLadar() {
  robot::Stamped<robot::LadarScan> scan = client_.Ladar();
  if (scan.value.ranges_m.empty()) return std::nullopt;  // the robot has no LADAR fitted
  return scan;
}

}  // namespace overwatch::nodes
