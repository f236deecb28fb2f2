#pragma once
// Where an intruder is at a given sim time (see Intruder in arena.hpp for the motion contract).
#include <Eigen/Core>

#include "overwatch/sim/arena.hpp"

namespace overwatch::sim {

Eigen::Vector2d IntruderPosition(const Intruder& intruder, double time_s);

}  // namespace overwatch::sim
