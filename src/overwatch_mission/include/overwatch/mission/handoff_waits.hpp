#pragma once
// Hand-off waits, from a run's state transitions (either transport): how long the team stood
// between one bound and the next. A wait opens when a bound ends (a robot leaves BOUND FORWARD)
// while some robot is in WATCH and no other robot is in BOUND FORWARD, and closes when any robot next enters BOUND FORWARD. A wait still
// open at end_s lasts until end_s, unless every robot that appears in the transitions is in END
// by then (nobody is left to hand off to). With two robots this is the time the watcher waited
// for its companion's WATCHING; with more it is the team's wait for whoever moves next.
#include <vector>

#include "overwatch/mission/mission_metrics.hpp"

namespace overwatch::mission {

// Every wait, in sim seconds, in the order they opened. transitions in time order.
std::vector<double> HandoffWaits(const std::vector<Transition>& transitions, double end_s);

}  // namespace overwatch::mission
