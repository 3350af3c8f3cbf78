// swarm/trajectory (idl/swarm.idl) <-> swarm::bspline::TrajectoryMessage.
//
// Lifetime: to_msg copies the control points into `storage` and the sample's
// sequence borrows it (_release = false): the sample is valid while
// `storage` lives and is not modified. from_msg copies everything. Whether
// the message describes a valid spline is bspline::from_message's to judge.
#pragma once

#include <vector>

#include "swarm.h"
#include "swarm/bspline/trajectory_message.hpp"

namespace swarm::dds {

swarm_msgs_Trajectory to_msg(const bspline::TrajectoryMessage& message,
                             std::vector<swarm_msgs_Vec3>& storage);
bspline::TrajectoryMessage from_msg(const swarm_msgs_Trajectory& msg);

}  // namespace swarm::dds
