#include "swarm/dds/qos.hpp"

#include <cmath>

namespace swarm::dds {
namespace {

dds_duration_t seconds(double s) { return static_cast<dds_duration_t>(std::llround(s * 1e9)); }

// Reliable writers may block this long when a reader's cache is full before
// write returns a timeout; longer than any lockstep tick, short enough that a
// stuck reader cannot hang a process.
constexpr double kMaxBlockingTimeS = 1.0;

void reliable(dds_qos_t* q) {
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, seconds(kMaxBlockingTimeS));
}
void best_effort(dds_qos_t* q) { dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0); }
void keep_last(dds_qos_t* q, int32_t depth) { dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth); }

void transient_local_last(dds_qos_t* q) {
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  // Cyclone takes the depth served to late joiners from the durability
  // service, not from the history QoS (NOTES.md).
  dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
}

}  // namespace

const char* to_string(QosProfile profile) {
  switch (profile) {
    case QosProfile::kOdometry:
      return "odometry";
    case QosProfile::kTrajectory:
      return "trajectory";
    case QosProfile::kHeartbeat:
      return "heartbeat";
    case QosProfile::kMission:
      return "mission";
    case QosProfile::kCommand:
      return "command";
    case QosProfile::kClock:
      return "clock";
    case QosProfile::kSimStateLockstep:
      return "sim-state-lockstep";
    case QosProfile::kSimStateRealtime:
      return "sim-state-realtime";
    case QosProfile::kDepth:
      return "depth";
    case QosProfile::kDepthLockstep:
      return "depth-lockstep";
    case QosProfile::kActuators:
      return "actuators";
    case QosProfile::kEvents:
      return "events";
    case QosProfile::kMapUpdate:
      return "map-update";
  }
  return "unknown";
}

QosPtr make_qos(QosProfile profile, const HeartbeatTiming& timing) {
  QosPtr q(dds_create_qos());
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  switch (profile) {
    case QosProfile::kOdometry:
    case QosProfile::kDepth:
    case QosProfile::kSimStateRealtime:
      best_effort(q.get());
      keep_last(q.get(), 1);
      break;
    case QosProfile::kTrajectory:
      // DESIGN.md says keep-last 1; a depth of kTrajectoryDepth keeps a
      // fast peer's next plan from replacing, in the writer's or a reader's
      // cache, the one a lockstep tick announces (tick k uses exactly the
      // plan of tick k-1). Lockstep bounds the lag to one tick.
      reliable(q.get());
      keep_last(q.get(), kTrajectoryDepth);
      break;
    case QosProfile::kClock:
    case QosProfile::kSimStateLockstep:
    case QosProfile::kDepthLockstep:
    case QosProfile::kActuators:
      reliable(q.get());
      keep_last(q.get(), 1);
      break;
    case QosProfile::kHeartbeat:
      reliable(q.get());
      keep_last(q.get(), 1);
      dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, seconds(timing.liveliness_lease_s));
      dds_qset_deadline(q.get(), seconds(timing.deadline_s));
      break;
    case QosProfile::kMission:
    case QosProfile::kCommand:
      reliable(q.get());
      keep_last(q.get(), 1);
      transient_local_last(q.get());
      break;
    case QosProfile::kMapUpdate:
      // Reliable: an update lists changes, which a lost sample would drop
      // for good, and lockstep fuses every peer's update at a fixed tick
      // (the receivers wait for it). Over a lossy radio link the writer
      // resends what a reader misses.
      reliable(q.get());
      keep_last(q.get(), kMapUpdateDepth);
      break;
    case QosProfile::kEvents:
      reliable(q.get());
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
      dds_qset_resource_limits(q.get(), kEventsMaxBuffered, DDS_LENGTH_UNLIMITED,
                               DDS_LENGTH_UNLIMITED);
      // A late joiner (a restarted agent) gets the recent events: who lies
      // on the ground where.
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_durability_service(q.get(), 0, DDS_HISTORY_KEEP_LAST, kEventsLateJoinerDepth,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
      break;
  }
  return q;
}

}  // namespace swarm::dds
