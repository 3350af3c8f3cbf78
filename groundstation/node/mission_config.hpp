// The ground station's mission settings from the scenario's 'mission' and
// 'groundstation' sections. The route comes either from a POI file, planned
// as a prize-collecting TSP with time windows (paper Sec. III-D), or from a
// hand-written waypoint list (flight tests without the planner).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/common/scenario.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/formation/formation_shape.hpp"
#include "swarm/groundstation/fleet_mission.hpp"
#include "swarm/groundstation/live_explored_map.hpp"
#include "swarm/groundstation/planner.hpp"
#include "swarm/groundstation/poi.hpp"
#include "swarm/membership/swarm_membership.hpp"
#include "swarm/trajectory/global_reference.hpp"

namespace swarm::groundstation {

struct RouteWaypoint {
  uint32_t poi_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  double service_time_s = 0.0;                         // s, hover at the waypoint
  double window_open_s = 0.0;                          // s, mission time
  double window_close_s = 1.0e6;                       // s, mission time
  // s, mission time: when the central reference reaches it (service
  // starts), and when it first comes within the arrival radius (the event
  // the flown arrival records); 0 / -1 until the tour is timed.
  double planned_arrival_s = 0.0;
  double planned_entry_s = -1.0;
  double prize = 0.0;  // value of visiting (POI file), 0 for waypoints
  std::string name;    // for the report
};

struct MissionConfig {
  uint32_t mission_id = 1;
  double cruise_speed_mps = 2.0;         // m/s (DESIGN.md reference: 2 m/s)
  double flight_time_budget_s = 1200.0;  // s
  // s, from EXECUTE until the central reference starts; every UAV climbs to
  // its formation slot in this time (must fit the slowest take-off move).
  double takeoff_duration_s = 8.0;
  double cruise_altitude_m = 2.0;  // m above home, of the route's ends
  // The central reference's time allocation, the agents' own
  // (agent.flight.time_allocation of the scenario): the tour is timed with it.
  trajectory::TimeAllocationParams reference_timing;
  // A tour whose reference misses a window is planned again with every leg
  // this much slower (factor 1 + k * step on attempt k), at most
  // timing_attempts times in all; then the mission is refused.
  int timing_attempts = 4;
  double timing_leg_factor_step = 0.1;
  formation::FormationSpec formation;  // shape and edge length; uav_count = swarm size
  std::string poi_file;                // absolute; empty: use `waypoints`
  PlannerParams planner;
  std::vector<RouteWaypoint> waypoints;  // hand-written route, home excluded
  // Section `fleet`: the swarm is selected from the fleet (select_fleet),
  // which then sets the cruise speed and the flight-time budget; without
  // it every agent of the scenario flies and the two keys above apply.
  std::optional<FleetMissionParams> fleet;
  // The selection, once select_fleet ran (members, central, envelope, POIs
  // the swarm's sensors cannot serve).
  std::optional<FleetSelection> selection;

  // `resolve` turns a path relative to the scenario file into an absolute one.
  template <class Resolve>
  void load(const ConfigNode& node, int swarm_size, Resolve&& resolve) {
    if (auto f = node.optional_child("fleet")) {
      fleet.emplace();
      fleet->load(*f, resolve);
      for (const char* key : {"cruise_speed_mps", "flight_time_budget_s"}) {
        if (node.has(key)) {
          node.fail(key, "is derived from the fleet selection (section 'fleet'); remove it");
        }
      }
      swarm_size = fleet->formation_size;
    }
    load_common(node, swarm_size);
    std::string file;
    node.read("poi_file", file);
    if (!file.empty()) poi_file = resolve(file);
    node.reject_unknown_keys();
    if (poi_file.empty() && waypoints.empty()) {
      node.fail("waypoints", "is empty and no poi_file is given: the mission has no route");
    }
  }

 private:
  void load_common(const ConfigNode& node, int swarm_size);
};

struct DispatchParams {
  // s (wall): how long to wait for every agent to report the mission.
  double ready_timeout_s = 60.0;
  // s (sim): EXECUTE takes effect this long after the newest clock sample
  // (after time 0 when the clock has not started: in lockstep simworld waits
  // for EXECUTE), so that every agent acts on the same tick.
  double execute_margin_s = 1.0;
  // s (wall): refresh period of the progress line.
  double progress_period_s = 5.0;
  // s (wall): after every UAV has landed, how long to wait for simworld to
  // end the run before exiting anyway.
  double end_wait_s = 10.0;
  // m: the central UAV has reached a POI when it comes this close to it.
  double arrival_radius_m = 1.0;
  // How members are found lost and the central re-elected: the agents'
  // own rules and parameters (scenario section agent.membership), not
  // loaded from the groundstation section.
  MembershipParams membership;
  // The live explored map (groundstation --explored-map): its bounds
  // (section groundstation.live_map) and the leaf size and sensor model of
  // the agents' explored maps (scenario section agent.explored_map, not
  // loaded from the groundstation section), so that it compares with them.
  LiveMapParams live_map;
  exploredmap::ExploredMapParams explored_map;
  // Whether the agents share map updates (agent.map_share.enabled): without
  // them there is no live map to keep.
  bool map_share_enabled = false;

  void load(const ConfigNode& node);
};

// Selects the swarm from `mission.fleet` for the mission's POIs (their
// sensors) and applies it: cruise speed and flight-time budget from the
// selection, mission.selection set. The members must be agents the scenario
// runs (ids 1..swarm.count) and the central one the UAV that spawns at home
// (swarm.central_id). Throws ConfigError with the reason otherwise.
void select_fleet(MissionConfig& mission, const SwarmSpec& swarm);

// The route to fly and when: the hand-written waypoints, or the planner's
// tour of the POI file (logged with prize, bound and optimality), timed with
// the central reference (tour_timing.hpp). Throws ConfigError for an
// unreadable POI file, and when no tour found within timing_attempts has a
// reference that meets its windows (the mission cannot be flown).
struct TimedRoute {
  std::vector<RouteWaypoint> waypoints;  // home excluded
  double planned_return_s = 0.0;         // s, mission time, back above home
  // The planner's result for this tour (prize, bound, optimality, travel
  // time); absent for hand-written waypoints.
  std::optional<PlanResult> plan;
};
TimedRoute make_route(const MissionConfig& mission, const Eigen::Vector3d& home,
                      double arrival_radius_m);
// The same with the POIs given instead of read from mission.poi_file (the
// operator console's edited POIs); messages name input.source. Only the
// POIs, their area and the start time of `input` are used: the swarm leaves
// from `home` (the scenario's), as with the file.
TimedRoute make_route(const MissionConfig& mission, MissionInput input, const Eigen::Vector3d& home,
                      double arrival_radius_m);

// The scenario's mission as the ground station flies it: section 'mission'
// (without the fleet selection, select_fleet) and the agents' own reference
// timing (agent.flight.time_allocation), which the tour is timed with.
MissionConfig load_mission_config(const Scenario& scenario);
// Section 'groundstation', with the agents' membership rules
// (agent.membership).
DispatchParams load_dispatch_params(const Scenario& scenario);

// The mission's waypoints as the agents receive them (home, the route, home
// again) with the route's planned arrivals, and the fields the central
// reference is timed with (take-off duration, cruise altitude and speed).
MissionPlan route_plan(const MissionConfig& mission, const Eigen::Vector3d& home,
                       const TimedRoute& route);

}  // namespace swarm::groundstation
