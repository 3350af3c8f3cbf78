// sim/actuators (idl/sim.idl) <-> swarm::ActuatorCommand.
//
// Lifetime: to_msg does not copy the rotor speeds: the sample's sequence
// borrows command.rotor_speeds (_release = false), so the sample is valid
// while `command` lives and its speeds are not resized. from_msg copies.
#pragma once

#include "sim.h"
#include "swarm/common/swarm_link.hpp"

namespace swarm::dds {

swarm_msgs_Actuators to_msg(const ActuatorCommand& command);
ActuatorCommand from_msg(const swarm_msgs_Actuators& msg);

}  // namespace swarm::dds
