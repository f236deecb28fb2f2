#include "overwatch/core/behavior/behavior_io.hpp"

namespace overwatch::behavior {

std::string_view to_string(State s) {
  switch (s) {
    case State::kStart:
      return "START";
    case State::kBoundForward:
      return "BOUND_FORWARD";
    case State::kWatch:
      return "WATCH";
    case State::kEnd:
      return "END";
  }
  return "UNKNOWN";
}

}  // namespace overwatch::behavior
