#include "overwatch/nodes/backend/sim_backend.hpp"

namespace overwatch::nodes {

SimBackend::SimBackend(const std::string& robot, const std::string& socket_path)
    : client_(socket_path) {
  if (client_.robot() != robot) {
    throw BackendError("world socket '" + socket_path + "' serves robot '" + client_.robot() +
                       "', not '" + robot + "'");
  }
}

std::optional<Stamped<behavior::LadarScan>> SimBackend::ReadLadar() {
  Stamped<behavior::LadarScan> scan = client_.Ladar();
  if (scan.value.ranges_m.empty()) return std::nullopt;  // the world fits no LADAR
  return scan;
}

}  // namespace overwatch::nodes
