// sim/clock (idl/sim.idl) <-> swarm::ClockTick.
//
// Lifetime: to_msg copies the live list into `storage` and the sample's
// sequence borrows it (_release = false): the sample is valid while
// `storage` lives and is not modified (simworld writes the same sample again
// as the keep-alive of a tick). from_msg copies everything.
#pragma once

#include <vector>

#include "sim.h"
#include "swarm/common/swarm_link.hpp"

namespace swarm::dds {

swarm_msgs_Clock to_msg(const ClockTick& tick, std::vector<swarm_msgs_TrajectoryMark>& storage);
ClockTick from_msg(const swarm_msgs_Clock& msg);

}  // namespace swarm::dds
