#pragma once
// Serves one world IPC request for one robot against the simulator (protocol.hpp). Never
// throws for bad input: a malformed or unknown request yields a kBadRequest response, a
// simulator exception a kFailed one.
#include <string>

#include "overwatch/nodes/world/wire.hpp"
#include "overwatch/sim/world.hpp"

namespace overwatch::nodes::world {

wire::Bytes Dispatch(sim::World& world, const std::string& robot, const wire::Bytes& request);

}  // namespace overwatch::nodes::world
