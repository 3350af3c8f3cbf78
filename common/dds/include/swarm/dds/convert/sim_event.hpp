// sim/events (idl/sim.idl) <-> swarm::SimEvent. Everything is copied; the
// detail is cut to the IDL's 128 characters.
#pragma once

#include <cstdint>

#include "sim.h"
#include "swarm/common/sim_event.hpp"

namespace swarm::dds {

swarm_msgs_SimEventKind to_msg(SimEventKind kind);
SimEventKind from_msg(swarm_msgs_SimEventKind kind);

// `tick` is the control tick the event happened in.
swarm_msgs_SimEvent to_msg(const SimEvent& event, uint64_t tick);
SimEvent from_msg(const swarm_msgs_SimEvent& msg);

}  // namespace swarm::dds
