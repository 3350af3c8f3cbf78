// The solver's view of a mission: a prize-collecting TSP with time windows
// and a flight-time budget (the orienteering problem with time windows).
//
// Node 0 is home (start and end), nodes 1..n are POIs. A tour leaves home at
// `start_time_s`, starts service at node i at T_i in [open_i, close_i]
// (waiting before open_i is allowed), leaves at T_i + service_i, and must be
// back home by `deadline_s`. travel_s(i, j) is the flight time of the direct
// leg i -> j; it need not satisfy the triangle inequality (the benchmark
// sets truncate distances).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace swarm::groundstation {

struct PlanningProblem {
  std::string name;                    // for reports
  std::vector<std::uint32_t> poi_ids;  // per node; poi_ids[0] = 0 (home)
  std::vector<double> prize;           // per node; prize[0] = 0
  std::vector<double> open_s;          // per node [s]
  std::vector<double> close_s;         // per node [s]
  std::vector<double> service_s;       // per node [s]
  Eigen::MatrixXd travel_s;            // flight time of each direct leg [s]
  double start_time_s = 0.0;           // departure from home [s]
  double deadline_s = 0.0;             // latest return home [s]

  // Number of nodes including home.
  int node_count() const { return static_cast<int>(prize.size()); }
  // Throws std::invalid_argument when sizes disagree or numbers are not
  // finite/non-negative where they must be.
  void check_consistent() const;
};

}  // namespace swarm::groundstation
