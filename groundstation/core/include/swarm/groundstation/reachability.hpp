// Window tightening and arc elimination shared by the MILP and heuristics.
//
// earliest/latest are bounds on the start of service that every feasible
// tour respects; an arc i -> j survives only if some feasible tour could use
// it. The bounds are tightened by fixed-point passes over predecessors and
// successors (a node can start no earlier than its earliest feasible
// predecessor allows, and no later than its latest feasible successor allows).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation {

// Legs shorter than this are lengthened to it in time propagation so that
// co-located POIs with zero service time cannot form zero-duration cycles in
// the MILP [s]. Far below any planning resolution.
inline constexpr double kMinimumLegS = 1e-4;

struct Reachability {
  std::vector<double> earliest_s;  // per node; node 0: departure time
  std::vector<double> latest_s;    // per node; node 0: deadline (arrival)
  std::vector<bool> reachable;     // node can be on a feasible tour (home: true)
  // arc(i, j): leg i -> j can be on a feasible tour; i == j never.
  std::vector<std::vector<bool>> arc;
  // Lower bound on the time from the start of service at i to the start of
  // service at j over any feasible path (infinity when none).
  Eigen::MatrixXd min_delay_s;

  // Time charged on leg i -> j by the schedule: service at i plus flight.
  static double leg_cost(const PlanningProblem& p, int i, int j) {
    return p.service_s[i] + p.travel_s(i, j);
  }
  // True if some feasible tour can visit both i and j (in either order).
  bool compatible(int i, int j) const;
};

Reachability analyse_reachability(const PlanningProblem& problem);

}  // namespace swarm::groundstation
