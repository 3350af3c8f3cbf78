#include "swarm/dds/convert/sim_event.hpp"

#include <cstdio>

#include "swarm/dds/convert.hpp"

namespace swarm::dds {

// SimEventKind follows the IDL enum, so the conversion is the identity.
static_assert(static_cast<int>(SimEventKind::kCollisionObstacle) ==
              swarm_msgs_EVENT_COLLISION_OBSTACLE);
static_assert(static_cast<int>(SimEventKind::kCollisionUav) == swarm_msgs_EVENT_COLLISION_UAV);
static_assert(static_cast<int>(SimEventKind::kCollisionGround) ==
              swarm_msgs_EVENT_COLLISION_GROUND);
static_assert(static_cast<int>(SimEventKind::kSpawned) == swarm_msgs_EVENT_SPAWNED);
static_assert(static_cast<int>(SimEventKind::kLanded) == swarm_msgs_EVENT_LANDED);
static_assert(static_cast<int>(SimEventKind::kFailed) == swarm_msgs_EVENT_FAILED);
static_assert(static_cast<int>(SimEventKind::kCrashed) == swarm_msgs_EVENT_CRASHED);
static_assert(static_cast<int>(SimEventKind::kSimEnd) == swarm_msgs_EVENT_SIM_END);

swarm_msgs_SimEventKind to_msg(SimEventKind kind) {
  return static_cast<swarm_msgs_SimEventKind>(static_cast<int>(kind));
}

SimEventKind from_msg(swarm_msgs_SimEventKind kind) {
  return static_cast<SimEventKind>(static_cast<int>(kind));
}

swarm_msgs_SimEvent to_msg(const SimEvent& event, uint64_t tick) {
  swarm_msgs_SimEvent e{};
  e.tick = tick;
  e.stamp = event.time;
  e.kind = to_msg(event.kind);
  e.uav_id = event.uav_id;
  e.other_uav_id = event.other_uav_id;
  e.obstacle_index = event.obstacle_index;
  e.position = to_msg(event.position);
  std::snprintf(e.detail, sizeof(e.detail), "%s", event.detail.c_str());
  return e;
}

SimEvent from_msg(const swarm_msgs_SimEvent& msg) {
  SimEvent e;
  e.kind = from_msg(msg.kind);
  e.time = msg.stamp;
  e.uav_id = msg.uav_id;
  e.other_uav_id = msg.other_uav_id;
  e.obstacle_index = msg.obstacle_index;
  e.position = from_msg(msg.position);
  e.detail = msg.detail;
  return e;
}

}  // namespace swarm::dds
