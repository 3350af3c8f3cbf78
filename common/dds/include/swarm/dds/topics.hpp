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

#define SWARM_TOPIC(Type, topic_name, qos)                                        \
  template <>                                                                     \
  struct TopicTraits<Type> {                                                      \
    static constexpr const char* kName = topic_name;                              \
    static constexpr QosProfile kDefaultQos = qos;                                \
    static const dds_topic_descriptor_t* descriptor() { return &Type##_desc; }   \
  }

SWARM_TOPIC(swarm_msgs_Odometry, "swarm/odometry", QosProfile::kOdometry);
SWARM_TOPIC(swarm_msgs_Trajectory, "swarm/trajectory", QosProfile::kTrajectory);
SWARM_TOPIC(swarm_msgs_Heartbeat, "swarm/heartbeat", QosProfile::kHeartbeat);
SWARM_TOPIC(swarm_msgs_Mission, "gs/mission", QosProfile::kMission);
SWARM_TOPIC(swarm_msgs_Command, "gs/command", QosProfile::kCommand);
SWARM_TOPIC(swarm_msgs_Clock, "sim/clock", QosProfile::kClock);
SWARM_TOPIC(swarm_msgs_SimState, "sim/state", QosProfile::kSimStateLockstep);
SWARM_TOPIC(swarm_msgs_DepthImage, "sim/depth", QosProfile::kDepth);
SWARM_TOPIC(swarm_msgs_Actuators, "sim/actuators", QosProfile::kActuators);
SWARM_TOPIC(swarm_msgs_SimEvent, "sim/events", QosProfile::kEvents);

#undef SWARM_TOPIC

}  // namespace swarm::dds
