// sim/state (idl/sim.idl) <-> swarm::OwnState. Everything is copied; the
// landed, crashed and failsafe flags travel as the SIM_FLAG_* bit mask.
#pragma once

#include "sim.h"
#include "swarm/common/swarm_link.hpp"

namespace swarm::dds {

swarm_msgs_SimState to_msg(const OwnState& state);
OwnState from_msg(const swarm_msgs_SimState& msg);

}  // namespace swarm::dds
