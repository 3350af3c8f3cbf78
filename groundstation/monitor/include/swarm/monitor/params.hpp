// Parameters of swarm-monitor: refresh, rate window, discovery wait and the
// alert thresholds. Loaded from YAML (docs/monitor.md lists every key); the
// command line may override the timing keys.
#pragma once

#include "swarm/common/config.hpp"

namespace swarm::monitor {

struct MonitorParams {
  // s wall between two refreshes of the terminal view / two JSON lines.
  double refresh_period_s = 1.0;
  // s wall, length of the sliding window over which rates are measured.
  double rate_window_s = 2.0;
  // s wall, upper bound of the observation before a --once snapshot: the
  // snapshot is printed as soon as every UAV of the mission is seen (and one
  // rate window has passed), at the latest after this time.
  double discovery_wait_s = 3.0;
  // s wall without a heartbeat before a UAV is declared lost. Agents send one
  // every 0.2 s (config/scenarios/default.yaml, agent.heartbeat_period_s)
  // inside a 1 s liveliness lease; a lost UAV is reported within 1 s.
  double heartbeat_lost_s = 1.0;
  // Hz, alert when a live UAV's rate over the window falls below these.
  // 0 disables the alert. Heartbeats come at 5 Hz (period 0.2 s); odometry
  // comes once per control tick in flight, far above 2 Hz even in a loaded
  // lockstep run (checked in flight states only: on the ground, before
  // EXECUTE, agents send it at about 1 Hz).
  double min_heartbeat_rate_hz = 2.0;
  double min_odometry_rate_hz = 2.0;
  // Trajectories are sent per replan, only while flying a mission, so this is
  // checked in the EXECUTING state only. Agents replan every few ticks (16-38
  // Hz were measured in a lockstep hover on 2 loaded cores); fewer than one
  // plan per second means the planner is stuck. 1 Hz also keeps every
  // default threshold measurable down to a 1 s window (validate()).
  double min_trajectory_rate_hz = 1.0;
  // m, the central UAV within this distance of the next POI counts as
  // arrived (the ground station's groundstation.arrival_radius_m default).
  double arrival_radius_m = 1.0;
  // Largest UAV id accepted; samples with other ids are rejected.
  int max_uav_id = 64;

  void load(const ConfigNode& node);
  void validate() const;
};

}  // namespace swarm::monitor
