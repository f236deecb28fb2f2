#pragma once
// The one place that maps `--backend NAME` to a robot::Robot implementation. Adding a hardware
// backend means one enumerator, one case here and its class; the bridge and topics are untouched.
#include <memory>
#include <string>
#include <string_view>

#include "overwatch/robot/robot.hpp"

namespace overwatch::nodes {

enum class BackendKind { kSim };
std::string_view to_string(BackendKind kind);
// Throws std::invalid_argument naming the value and the allowed names.
BackendKind ParseBackendKind(std::string_view name);

struct BackendOptions {
  BackendKind kind = BackendKind::kSim;
  std::string robot;         // e.g. "r4"
  std::string world_socket;  // kSim: path of this robot's world socket
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

// The robot the bridge drives: kSim is WorldRobot (the shared simulated world over the world
// IPC). Throws robot::RobotError when it cannot be reached.
std::unique_ptr<robot::Robot> MakeRobot(const BackendOptions& options);

}  // namespace overwatch::nodes
