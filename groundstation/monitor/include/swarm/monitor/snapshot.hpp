// One refresh of the monitor: everything the terminal view and the JSON line
// show (docs/monitor.md documents each field). Plain data.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/monitor/inputs.hpp"
#include "swarm/monitor/qos_compat.hpp"

namespace swarm::monitor {

enum class UavStatus {
  kLive,    // heartbeats arrive and nothing says otherwise
  kLost,    // see lost_reasons
  kUnseen,  // in the mission, no heartbeat yet, still within the discovery grace
};
const char* to_string(UavStatus s);

struct UavSnapshot {
  uint16_t id = 0;
  UavStatus status = UavStatus::kUnseen;
  // "heartbeat_timeout", "liveliness_lost", "sim_failed", "never_seen".
  std::vector<std::string> lost_reasons;
  bool in_mission = false;  // has a slot in the mission's formation
  std::string state = "UNKNOWN";
  bool is_central = false;
  uint32_t mission_id = 0;
  uint32_t heartbeat_seq = 0;
  uint64_t last_tick = 0;
  std::optional<double> flight_time_left_s;
  std::optional<double> heartbeat_age_s;
  std::optional<double> odometry_age_s;
  std::optional<double> trajectory_age_s;
  double heartbeat_rate_hz = 0.0;
  double odometry_rate_hz = 0.0;
  double trajectory_rate_hz = 0.0;
  // swarm/map_update (collective perception; 0 with sharing off).
  double map_update_rate_hz = 0.0;
  double map_update_bytes_per_s = 0.0;      // wire size of the samples (inputs.hpp)
  std::size_t map_updates = 0;              // seen since the monitor started
  std::optional<Eigen::Vector3d> position;  // m, newest odometry
  std::optional<double> speed_mps;
  std::optional<double> odometry_stamp;  // s, sender time of `position`
  std::optional<uint32_t> trajectory_seq;
  std::optional<double> formation_deviation_m;  // e_i against the central
  std::optional<double> desired_distance_m;     // d0_i
  std::optional<bool> liveliness_alive;         // from the heartbeat reader
  uint32_t deadline_missed = 0;
  bool failed_by_sim = false;  // simworld's EVENT_FAILED
};

struct SwarmSnapshot {
  std::optional<uint32_t> mission_id;
  std::optional<uint16_t> mission_central_id;  // as dispatched
  std::optional<uint16_t> central_id;          // live UAV whose heartbeat says central
  std::string formation_shape;
  std::optional<double> formation_scale_m;
  std::optional<double> formation_laplacian;  // paper Eq. 1 over live slotted UAVs
  int formation_members = 0;
  std::optional<std::string> last_command;
  std::optional<uint32_t> last_command_seq;
  std::optional<double> execute_time;  // s, EXECUTE effective time
  std::optional<double> sim_time;
  std::optional<uint64_t> tick;
  std::optional<bool> lockstep;
  std::optional<double> mission_time;  // s since EXECUTE took effect
  std::optional<double> progress;      // fraction of POIs passed
  int pois_total = 0;
  int pois_passed = 0;
  int pois_in_window = 0;
  std::optional<uint32_t> next_poi;
  bool progress_joined_late = false;
  int live = 0;
  int lost = 0;
};

struct ParticipantSnapshot {
  ParticipantInput info;
  std::vector<std::string> writes;  // topic names
  std::vector<std::string> reads;
};

struct DdsSnapshot {
  uint32_t domain_id = 0;
  std::vector<ParticipantSnapshot> participants;
  int endpoints = 0;
  std::vector<OwnReaderStatus> own_readers;
  std::vector<QosMismatch> qos_mismatches;
  uint64_t rejected_samples = 0;
};

struct Alert {
  // "uav_lost", "rate_low", "deadline_missed", "no_central", "several_central",
  // "qos_incompatible" (own reader), "qos_mismatch" (discovered endpoints),
  // "samples_rejected".
  std::string kind;
  std::optional<uint16_t> uav_id;
  std::string topic;
  std::string detail;
  std::optional<double> value;
  std::optional<double> threshold;
};

struct Snapshot {
  double monitor_time_s = 0.0;  // s since the monitor started
  std::vector<UavSnapshot> uavs;
  SwarmSnapshot swarm;
  DdsSnapshot dds;
  std::vector<Alert> alerts;
};

}  // namespace swarm::monitor
