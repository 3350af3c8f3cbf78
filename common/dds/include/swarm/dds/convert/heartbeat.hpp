// swarm/heartbeat (idl/swarm.idl) <-> swarm::Heartbeat, and the agent state
// enum. Everything is copied.
#pragma once

#include "swarm.h"
#include "swarm/common/swarm_link.hpp"

namespace swarm::dds {

// MissionState follows the IDL's AgentState, so the mapping is the identity
// (checked at compile time). A value outside the enum comes back as such and
// names itself "UNKNOWN"; the readers' validation rejects those samples.
// from_msg takes the field by reference for the reason command.hpp gives.
swarm_msgs_AgentState to_msg(MissionState state);
MissionState from_msg(const swarm_msgs_AgentState& state);

swarm_msgs_Heartbeat to_msg(const Heartbeat& heartbeat);
Heartbeat from_msg(const swarm_msgs_Heartbeat& msg);

}  // namespace swarm::dds
