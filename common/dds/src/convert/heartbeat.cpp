#include "swarm/dds/convert/heartbeat.hpp"

#include <algorithm>
#include <cstring>

#include "swarm/dds/convert.hpp"

namespace swarm::dds {

static_assert(static_cast<int>(MissionState::kBoot) == swarm_msgs_AGENT_BOOT);
static_assert(static_cast<int>(MissionState::kReady) == swarm_msgs_AGENT_READY);
static_assert(static_cast<int>(MissionState::kMissionReceived) ==
              swarm_msgs_AGENT_MISSION_RECEIVED);
static_assert(static_cast<int>(MissionState::kTakeoff) == swarm_msgs_AGENT_TAKEOFF);
static_assert(static_cast<int>(MissionState::kExecuting) == swarm_msgs_AGENT_EXECUTING);
static_assert(static_cast<int>(MissionState::kReturnHome) == swarm_msgs_AGENT_RETURN_HOME);
static_assert(static_cast<int>(MissionState::kLanding) == swarm_msgs_AGENT_LANDING);
static_assert(static_cast<int>(MissionState::kLanded) == swarm_msgs_AGENT_LANDED);
static_assert(static_cast<int>(MissionState::kFailsafe) == swarm_msgs_AGENT_FAILSAFE);
static_assert(static_cast<int>(MissionState::kAborted) == swarm_msgs_AGENT_ABORTED);
static_assert(static_cast<int>(MissionState::kStandby) == swarm_msgs_AGENT_STANDBY);
static_assert(static_cast<int>(MissionState::kRejected) == swarm_msgs_AGENT_REJECTED);
static_assert(Heartbeat::kMaxDetail + 1 == sizeof(swarm_msgs_Heartbeat{}.detail),
              "Heartbeat::kMaxDetail follows idl/swarm.idl");

swarm_msgs_AgentState to_msg(MissionState state) {
  return static_cast<swarm_msgs_AgentState>(static_cast<int>(state));
}

MissionState from_msg(const swarm_msgs_AgentState& state) {
  return static_cast<MissionState>(enumerator_value(state));
}

swarm_msgs_Heartbeat to_msg(const Heartbeat& heartbeat) {
  swarm_msgs_Heartbeat hb{};
  hb.uav_id = heartbeat.uav_id;
  hb.seq = heartbeat.seq;
  hb.stamp = heartbeat.stamp;
  hb.state = to_msg(heartbeat.state);
  hb.is_central = heartbeat.is_central;
  hb.mission_id = heartbeat.mission_id;
  hb.flight_time_left = heartbeat.flight_time_left;
  hb.last_tick = heartbeat.last_tick;
  hb.execute_time = heartbeat.execute_time;
  hb.execute_seq = heartbeat.execute_seq;
  const std::size_t n = std::min(heartbeat.detail.size(), Heartbeat::kMaxDetail);
  std::memcpy(hb.detail, heartbeat.detail.data(), n);
  hb.detail[n] = '\0';
  return hb;
}

Heartbeat from_msg(const swarm_msgs_Heartbeat& msg) {
  Heartbeat hb;
  hb.uav_id = msg.uav_id;
  hb.seq = msg.seq;
  hb.stamp = msg.stamp;
  hb.state = from_msg(msg.state);
  hb.is_central = msg.is_central;
  hb.mission_id = msg.mission_id;
  hb.flight_time_left = msg.flight_time_left;
  hb.last_tick = msg.last_tick;
  hb.execute_time = msg.execute_time;
  hb.execute_seq = msg.execute_seq;
  hb.detail.assign(msg.detail, strnlen(msg.detail, Heartbeat::kMaxDetail));
  return hb;
}

}  // namespace swarm::dds
