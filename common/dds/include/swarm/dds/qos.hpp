// The named QoS profiles of DESIGN.md, one per topic role.
#pragma once

#include <dds/dds.h>

#include <memory>

namespace swarm::dds {

enum class QosProfile {
  kOdometry,          // swarm/odometry: best-effort, keep-last 1, volatile
  kTrajectory,        // swarm/trajectory: reliable, keep-last kTrajectoryDepth
  kHeartbeat,         // swarm/heartbeat: reliable, keep-last 1, liveliness + deadline
  kMission,           // gs/mission: reliable, transient-local, keep-last 1
  kCommand,           // gs/command: reliable, transient-local, keep-last 1
  kClock,             // sim/clock: reliable, keep-last 1
  kSimStateLockstep,  // sim/state in lockstep: reliable, keep-last 1 per UAV
  kSimStateRealtime,  // sim/state in real time: best-effort, keep-last 1
  kDepth,             // sim/depth in real time: best-effort, keep-last 1
  kDepthLockstep,     // sim/depth in lockstep: reliable, keep-last 1 (agents wait for it)
  kActuators,         // sim/actuators: reliable, keep-last 1 per UAV
  kEvents,            // sim/events: reliable, keep-all (bounded), transient-local (last
                      // kEventsLateJoinerDepth)
  kMapUpdate,         // swarm/map_update: reliable, keep-last kMapUpdateDepth per UAV
};

const char* to_string(QosProfile profile);

// Timing parameters of the heartbeat profile (DESIGN.md: lease about 1 s).
struct HeartbeatTiming {
  double liveliness_lease_s = 1.0;  // automatic liveliness lease
  double deadline_s = 1.0;          // max period between heartbeats per instance
};

// History depth per UAV of swarm/trajectory (see qos.cpp for why not 1).
inline constexpr int32_t kTrajectoryDepth = 4;

// History depth per UAV of swarm/map_update: updates are changes, so every
// one counts; 4 covers a receiver two seconds behind at the default 0.5 s
// period before the oldest is replaced.
inline constexpr int32_t kMapUpdateDepth = 4;

// Most sim/events samples a reader buffers before the writer blocks
// (reliable keep-all needs a bound; one mission produces far fewer).
inline constexpr int kEventsMaxBuffered = 4096;
// sim/events served to a late joiner: a restarted agent learns where the
// UAVs on the ground lie (spawned, landed) from them (docs/resilience.md,
// "Nobody lands on it"). Every UAV's spawn and landing with room for the
// failures and contacts of a mission.
inline constexpr int32_t kEventsLateJoinerDepth = 512;

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

// Builds the QoS of a profile; the same object is used for the writer and
// the reader side so that they always match.
QosPtr make_qos(QosProfile profile, const HeartbeatTiming& timing = {});

}  // namespace swarm::dds
