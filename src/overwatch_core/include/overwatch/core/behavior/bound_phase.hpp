#pragma once
// The phases of one bound (BoundForward, bound_forward.hpp), on their own so that the behavior's
// outputs (behavior_io.hpp) can say which one is under way.
#include <cstdint>
#include <string_view>

namespace overwatch::behavior {

enum class BoundPhase : std::uint8_t {
  kIntoOpen,
  kSearch,
  kOrient,
  kScan,
  kToWall,
  kRotate,
  kToWaypoint,
  kRecover,
  kFinished,
};
std::string_view to_string(BoundPhase p);

}  // namespace overwatch::behavior
