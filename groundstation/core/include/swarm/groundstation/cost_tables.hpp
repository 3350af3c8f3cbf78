// The paper's two input tables of the planner (Sec. III-D) and the
// conversion of a mission into a PlanningProblem.
//  1. windows + prizes: per POI its prize, window open/close and service time;
//  2. travel costs: for every ordered pair (home and POIs) the time from the
//     start of service at i to arrival at j at the swarm's cruise speed,
//     *including* the service time at i (flight = straight-line distance /
//     cruise speed). Flight alone is symmetric; with service it is not.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/poi.hpp"

namespace swarm::groundstation {

struct PrizeWindowRow {
  std::uint32_t poi_id = 0;
  std::string name;
  double prize = 0.0;
  double window_open_s = 0.0;
  double window_close_s = 0.0;
  double service_s = 0.0;
};

struct CostTables {
  std::vector<PrizeWindowRow> prize_windows;  // one row per POI, file order
  std::vector<std::uint32_t> node_ids;        // table order; node_ids[0] = 0 (home)
  Eigen::MatrixXd flight_s;                   // flight time only [s]
  Eigen::MatrixXd cost_s;                     // service at i + flight i -> j [s]
};

// Throws ConfigError when the speed is not positive and finite.
CostTables make_cost_tables(const MissionInput& mission, double cruise_speed_m_s);

// Node 0 = home, nodes 1..n = POIs in file order; the tour must be home by
// start + flight_time_budget_s (the swarm takes off at the mission start).
PlanningProblem make_planning_problem(const MissionInput& mission, double cruise_speed_m_s,
                                      double flight_time_budget_s);

// Plain-text rendering of both tables, for the operator.
std::string format_cost_tables(const CostTables& tables);

}  // namespace swarm::groundstation
