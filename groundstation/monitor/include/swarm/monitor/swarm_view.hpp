// The monitor's model of the swarm: folds the observed samples and statuses
// (inputs.hpp) into per-UAV, swarm and DDS state, and builds a Snapshot with
// the alerts at a given time. All times are passed in; nothing here reads a
// clock, so the view is deterministic under test.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarm/monitor/inputs.hpp"
#include "swarm/monitor/mission_progress.hpp"
#include "swarm/monitor/params.hpp"
#include "swarm/monitor/sliding_rate.hpp"
#include "swarm/monitor/snapshot.hpp"

namespace swarm::monitor {

// s: time for a fresh participant to discover the swarm on one host (SPDP and
// SEDP over loopback take well under a second with deploy/cyclonedds/local.xml)
// plus one heartbeat period; a mission UAV unseen after the lost threshold
// plus this grace is reported lost.
inline constexpr double kDiscoveryGraceS = 1.0;

class SwarmView {
 public:
  // `start_s`: the monitor's time when it began to listen.
  SwarmView(const MonitorParams& params, uint32_t domain_id, double start_s);

  void on_heartbeat(const HeartbeatInput& hb, double now_s);
  void on_odometry(const Odometry& odom, double now_s);
  void on_trajectory(const TrajectoryInput& traj, double now_s);
  void on_map_update(const MapUpdateInput& update, double now_s);
  void on_mission(const MissionPlan& mission);
  void on_command(const CommandInput& command);
  void on_clock(const ClockInput& clock);
  void on_sim_event(const SimEvent& event);
  void on_liveliness(const LivelinessInput& change);
  void on_deadline_missed(const DeadlineMissInput& miss, double now_s);
  void on_participant(const ParticipantInput& participant);
  void on_participant_gone(const std::string& guid);
  void on_endpoint(const EndpointInput& endpoint);
  void on_endpoint_gone(const std::string& guid);
  void set_own_readers(std::vector<OwnReaderStatus> status) { own_readers_ = std::move(status); }

  // True when a mission is known and every UAV of its formation has sent a
  // heartbeat and an odometry sample: a --once snapshot can be taken.
  bool complete() const;
  Snapshot snapshot(double now_s) const;
  // The newest mission seen and the progress along its route.
  const std::optional<MissionPlan>& mission() const { return mission_; }
  const MissionProgress& progress() const { return progress_; }

 private:
  struct Uav {
    Uav(double window_s, double start_s)
        : heartbeat_rate(window_s, start_s),
          odometry_rate(window_s, start_s),
          trajectory_rate(window_s, start_s),
          map_update_rate(window_s, start_s) {}
    std::optional<HeartbeatInput> heartbeat;
    double first_heartbeat_s = 0.0;
    double state_since_s = 0.0;  // monitor time of the last state change
    std::optional<Odometry> odometry;
    std::optional<TrajectoryInput> trajectory;
    SlidingRate heartbeat_rate;
    SlidingRate odometry_rate;
    SlidingRate trajectory_rate;
    SlidingRate map_update_rate;  // amount: bytes
    uint32_t deadline_missed = 0;
    std::optional<double> last_deadline_miss_s;
    bool failed_by_sim = false;
  };

  Uav& uav(uint16_t id);
  UavSnapshot uav_snapshot(uint16_t id, const Uav& u, double now_s) const;
  std::optional<uint16_t> live_central(const std::vector<UavSnapshot>& uavs) const;
  void add_alerts(Snapshot& snap, double now_s) const;
  DdsSnapshot dds_snapshot() const;

  MonitorParams params_;
  uint32_t domain_id_;
  double start_s_;
  std::map<uint16_t, Uav> uavs_;
  std::optional<MissionPlan> mission_;
  std::optional<CommandInput> last_command_;
  std::optional<ClockInput> clock_;
  MissionProgress progress_;
  std::map<uint64_t, bool> writer_alive_;      // heartbeat writer -> alive
  std::map<uint64_t, uint16_t> instance_uav_;  // heartbeat instance -> UAV
  std::map<std::string, ParticipantInput> participants_;
  std::map<std::string, EndpointInput> endpoints_;
  std::vector<OwnReaderStatus> own_readers_;
};

}  // namespace swarm::monitor
