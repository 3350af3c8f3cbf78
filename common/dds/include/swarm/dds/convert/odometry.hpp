// swarm/odometry (idl/swarm.idl) <-> swarm::Odometry. Everything is copied;
// the orientation travels as it is (the agent sends a unit quaternion).
#pragma once

#include "swarm.h"
#include "swarm/common/swarm_link.hpp"

namespace swarm::dds {

swarm_msgs_Odometry to_msg(const Odometry& odometry);
Odometry from_msg(const swarm_msgs_Odometry& msg);

}  // namespace swarm::dds
