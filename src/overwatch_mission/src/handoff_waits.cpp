#include "overwatch/mission/handoff_waits.hpp"

#include <algorithm>
#include <map>
#include <string>

namespace overwatch::mission {

std::vector<double> HandoffWaits(const std::vector<Transition>& transitions, double end_s) {
  using behavior::State;
  std::map<std::string, State> state;
  bool open = false;  // (not std::optional: GCC 12 warns maybe-uninitialized on it here)
  double open_s = 0;
  std::vector<double> waits;
  for (const Transition& tr : transitions) {
    state[tr.robot] = tr.to;
    if (tr.to == State::kBoundForward) {
      if (open) waits.push_back(tr.t_s - open_s);
      open = false;
      continue;
    }
    const auto anyone_in = [&state](State s) {
      return std::any_of(state.begin(), state.end(), [s](const auto& kv) { return kv.second == s; });
    };
    // Not while another robot is bounding: over DDS the next mover's entry and this robot's
    // arrival are often stamped with the same tick, in either order, and the team did not wait.
    if (tr.from == State::kBoundForward && anyone_in(State::kWatch) &&
        !anyone_in(State::kBoundForward) && !open) {
      open = true;
      open_s = tr.t_s;
    }
  }
  const bool all_ended = std::all_of(state.begin(), state.end(), [](const auto& kv) {
    return kv.second == State::kEnd;
  });
  if (open && !all_ended) waits.push_back(std::max(0.0, end_s - open_s));
  return waits;
}

}  // namespace overwatch::mission
