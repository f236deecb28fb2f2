#include "overwatch/mission/mission_result.hpp"

namespace overwatch::mission {

std::string_view to_string(FailureKind kind) {
  switch (kind) {
    case FailureKind::kTimedOut: return "timed_out";
    case FailureKind::kNotAtEndpoint: return "not_at_endpoint";
    case FailureKind::kCollision: return "collision";
  }
  return "unknown";
}

}  // namespace overwatch::mission
