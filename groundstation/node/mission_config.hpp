// The ground station's mission settings from the scenario's 'mission' and
// 'groundstation' sections (the waypoint-file mission of issue 4; the TSP
// planner replaces the hand-written route in issue 7).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"

namespace swarm::groundstation {

struct RouteWaypoint {
  uint32_t poi_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  double service_time_s = 0.0;                         // s, hover at the waypoint
  double window_open_s = 0.0;                          // s, mission time
  double window_close_s = 1.0e6;                       // s, mission time
};

struct MissionConfig {
  uint32_t mission_id = 1;
  double cruise_speed_mps = 2.0;        // m/s (DESIGN.md reference: 2 m/s)
  double flight_time_budget_s = 1200.0; // s
  double formation_scale_m = 4.0;       // m, edge length (paper: 4 m square)
  std::vector<RouteWaypoint> waypoints; // in visiting order, home excluded

  void load(const ConfigNode& node);
};

struct DispatchParams {
  // s (wall): how long to wait for every agent to report the mission.
  double ready_timeout_s = 60.0;
  // s (sim): EXECUTE takes effect this far after the newest clock sample, so
  // that in lockstep every agent acts on the same tick.
  double execute_margin_s = 1.0;
  // s (wall): refresh period of the progress line.
  double progress_period_s = 5.0;
  // s (wall): an agent whose heartbeat is older than this counts as lost.
  double heartbeat_timeout_s = 3.0;

  void load(const ConfigNode& node);
};

}  // namespace swarm::groundstation
