#pragma once
// Serves one world IPC request (protocol.hpp) onto one robot of the simulator, through its
// robot::Robot (sim::SimulatedRobot): the same path into the World as the in-process runner.
// Never throws for bad input: a malformed or unknown request yields a kBadRequest response, a
// simulator exception a kFailed one.
#include "overwatch/nodes/world/wire.hpp"
#include "overwatch/sim/simulated_robot.hpp"

namespace overwatch::nodes::world {

// reuse: storage for the response (pass the previous response back: a camera frame then costs
// no allocation).
wire::Bytes Dispatch(sim::SimulatedRobot& robot, const wire::Bytes& request,
                     wire::Bytes reuse = {});

}  // namespace overwatch::nodes::world
