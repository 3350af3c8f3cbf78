// Topic names, generated types and default QoS of every topic in DESIGN.md.
#pragma once

#include <dds/dds.h>

#include "common.h"
#include "gs.h"
#include "sim.h"
#include "swarm.h"
#include "swarm/dds/qos.hpp"

namespace swarm::dds {

template <class T>
struct TopicTraits;

// kPerUav: a topic each agent writes about its own UAV only (its uav_id key).
// Its writers publish in the partition of that UAV ("uav3"), its readers
// subscribe to every UAV's ("uav*") and reject a sample whose uav_id is not
// its writer's (entities.hpp). With DDS Security the permissions grant agent
// N the partition "uavN" only, which binds its identity to its UAV id.
#define SWARM_TOPIC(Type, topic_name, qos, per_uav)                            \
  template <>                                                                  \
  struct TopicTraits<Type> {                                                   \
    static constexpr const char* kName = topic_name;                           \
    static constexpr QosProfile kDefaultQos = qos;                             \
    static constexpr bool kPerUav = per_uav;                                   \
    static const dds_topic_descriptor_t* descriptor() { return &Type##_desc; } \
  }

SWARM_TOPIC(swarm_msgs_Odometry, "swarm/odometry", QosProfile::kOdometry, true);
SWARM_TOPIC(swarm_msgs_Trajectory, "swarm/trajectory", QosProfile::kTrajectory, true);
SWARM_TOPIC(swarm_msgs_Heartbeat, "swarm/heartbeat", QosProfile::kHeartbeat, true);
SWARM_TOPIC(swarm_msgs_Mission, "gs/mission", QosProfile::kMission, false);
SWARM_TOPIC(swarm_msgs_Command, "gs/command", QosProfile::kCommand, false);
SWARM_TOPIC(swarm_msgs_Clock, "sim/clock", QosProfile::kClock, false);
SWARM_TOPIC(swarm_msgs_SimState, "sim/state", QosProfile::kSimStateLockstep, false);
SWARM_TOPIC(swarm_msgs_DepthImage, "sim/depth", QosProfile::kDepth, false);
SWARM_TOPIC(swarm_msgs_Actuators, "sim/actuators", QosProfile::kActuators, true);
SWARM_TOPIC(swarm_msgs_SimEvent, "sim/events", QosProfile::kEvents, false);

#undef SWARM_TOPIC

}  // namespace swarm::dds
