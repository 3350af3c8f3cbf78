// What the monitor's DDS node hands to the core: plain copies of the samples
// and statuses it observed, without any DDS type, so that the aggregation is
// tested on synthetic data. Times named *_s without "stamp" are the
// monitor's own monotonic clock (s since it started); stamps are the
// senders' (simulation or mission) time. The mission is handed over as the
// swarm::MissionPlan every process keeps (swarm/common/mission.hpp), the
// odometry as swarm::Odometry (swarm/common/swarm_link.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/mission.hpp"
#include "swarm/common/sim_event.hpp"
#include "swarm/common/swarm_link.hpp"

namespace swarm::monitor {

struct HeartbeatInput {
  uint16_t uav_id = 0;
  uint32_t seq = 0;
  double stamp = 0.0;  // s, agent clock
  std::string state;   // FSM state name ("EXECUTING", ...)
  bool is_central = false;
  uint32_t mission_id = 0;
  double flight_time_left_s = 0.0;
  uint64_t last_tick = 0;
  uint64_t writer_handle = 0;    // the sending writer (to map liveliness changes to a UAV)
  uint64_t instance_handle = 0;  // the UAV's instance (to map deadline misses to a UAV)
};

struct TrajectoryInput {
  uint16_t uav_id = 0;
  uint32_t seq = 0;
  double start_time = 0.0;  // s
};

// One swarm/map_update sample (collective perception).
struct MapUpdateInput {
  uint16_t uav_id = 0;
  uint32_t seq = 0;
  std::size_t bytes = 0;  // the sample's size on the wire: fixed fields + run streams
};

struct CommandInput {
  uint32_t mission_id = 0;
  std::string kind;             // "EXECUTE", "ABORT", "RETURN_HOME", "LAND"
  double issue_time = 0.0;      // s
  double effective_time = 0.0;  // s, agents' clock
  uint32_t seq = 0;
};

struct ClockInput {
  uint64_t tick = 0;
  double sim_time = 0.0;  // s
  bool lockstep = false;
};

// A change of a heartbeat writer's liveliness seen by the monitor's reader.
struct LivelinessInput {
  uint64_t writer_handle = 0;
  bool alive = false;
};

// A requested deadline missed on one heartbeat instance.
struct DeadlineMissInput {
  uint64_t instance_handle = 0;
};

// Offered / requested QoS of one endpoint, reduced to the request-offered
// policies the monitor compares. Infinite durations are +infinity.
struct EndpointQos {
  enum class Reliability { kBestEffort = 0, kReliable = 1 };
  // Ordered as in the DDS spec (VOLATILE < TRANSIENT_LOCAL < TRANSIENT < PERSISTENT).
  enum class Durability { kVolatile = 0, kTransientLocal = 1, kTransient = 2, kPersistent = 3 };
  // Ordered as in the DDS spec (AUTOMATIC < MANUAL_BY_PARTICIPANT < MANUAL_BY_TOPIC).
  enum class Liveliness { kAutomatic = 0, kManualByParticipant = 1, kManualByTopic = 2 };
  Reliability reliability = Reliability::kBestEffort;
  Durability durability = Durability::kVolatile;
  bool keep_all = false;
  int history_depth = 1;
  double deadline_s = 0.0;  // +inf = none
  Liveliness liveliness = Liveliness::kAutomatic;
  double liveliness_lease_s = 0.0;  // +inf = none
};

struct ParticipantInput {
  std::string guid;
  std::string host;            // Cyclone's __Hostname property; "" when absent
  std::string process;         // __ProcessName
  std::optional<int64_t> pid;  // __Pid
  bool is_self = false;        // the monitor's own participant
};

struct EndpointInput {
  std::string guid;
  std::string participant_guid;
  std::string topic;
  std::string type;
  bool is_writer = false;
  EndpointQos qos;
};

// Status of one of the monitor's own readers.
struct OwnReaderStatus {
  std::string topic;
  uint64_t rejected_samples = 0;  // failed validation (swarm::dds::Reader)
  std::string last_reject_reason;
  uint32_t requested_incompatible_qos = 0;  // total count
  std::string last_incompatible_policy;     // "" when none
  uint32_t matched_writers = 0;
};

}  // namespace swarm::monitor
