// What the planner returns: an ordered tour with its schedule and quality.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarm::groundstation {

struct PlanResult {
  // Visited POIs in order (home excluded) and their internal node indices.
  std::vector<std::uint32_t> tour_poi_ids;
  std::vector<int> tour_nodes;
  std::vector<double> arrival_s;        // arrival at each POI [s]
  std::vector<double> service_start_s;  // start of service (>= arrival) [s]
  double return_time_s = 0.0;           // arrival back home [s]
  double prize = 0.0;                   // collected prize [-]
  // Flight time summed over the legs (service and waiting excluded) [s];
  // the secondary objective.
  double travel_time_s = 0.0;
  double prize_bound = 0.0;  // proven upper bound on the prize [-]
  // (prize_bound - prize) / prize_bound, 0 when the bound is 0 [-].
  double relative_gap = 0.0;
  // True when the prize is proven maximal and, if the secondary objective
  // was requested, the travel time proven minimal among max-prize tours.
  bool optimal = false;
  bool prize_optimal = false;  // prize == prize_bound proven
  double seconds = 0.0;        // wall-clock solve time [s]
  std::string method;          // which path produced the tour
};

}  // namespace swarm::groundstation
