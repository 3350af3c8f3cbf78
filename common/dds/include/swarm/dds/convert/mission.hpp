// gs/mission (idl/gs.idl) <-> swarm::MissionPlan.
//
// Lifetime: to_msg copies the waypoints and slots into `storage` and the
// sample's sequences borrow that storage (_release = false, as every writer
// here does, so that the DDS free routines never touch it). The sample is
// valid while `storage` lives and is not modified: write it first. from_msg
// copies everything and keeps nothing of the sample.
#pragma once

#include <vector>

#include "gs.h"
#include "swarm/common/mission.hpp"

namespace swarm::dds {

struct MissionStorage {
  std::vector<swarm_msgs_Waypoint> waypoints;
  std::vector<swarm_msgs_FormationSlot> slots;
  std::vector<uint16_t> standby_ids;
};

swarm_msgs_Mission to_msg(const MissionPlan& plan, MissionStorage& storage);
MissionPlan from_msg(const swarm_msgs_Mission& msg);

}  // namespace swarm::dds
