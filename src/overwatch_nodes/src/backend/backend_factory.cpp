#include "overwatch/nodes/backend/backend_factory.hpp"

#include <stdexcept>

#include "overwatch/nodes/backend/world_robot.hpp"

namespace overwatch::nodes {

std::string_view to_string(BackendKind kind) {
  switch (kind) {
    case BackendKind::kSim: return "sim";
  }
  return "?";
}

BackendKind ParseBackendKind(std::string_view name) {
  if (name == "sim") return BackendKind::kSim;
  throw std::invalid_argument("backend '" + std::string(name) + "' is unknown; allowed: sim");
}

void BackendOptions::Validate() const {
  if (robot.empty()) throw std::invalid_argument("backend robot: must not be empty");
  if (kind == BackendKind::kSim && world_socket.empty()) {
    throw std::invalid_argument("backend world_socket: required for the sim backend");
  }
}

std::unique_ptr<robot::Robot> MakeRobot(const BackendOptions& options) {
  options.Validate();
  switch (options.kind) {
    case BackendKind::kSim:
      return std::make_unique<WorldRobot>(options.robot, options.world_socket);
  }
  throw std::invalid_argument("backend kind not handled");
}

}  // namespace overwatch::nodes
