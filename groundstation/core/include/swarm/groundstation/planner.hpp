// Entry point of mission planning: reachability analysis (window tightening,
// arc elimination), an iterated-local-search incumbent, the DSSR prize bound
// (which often proves the optimum), then the MILP through CBC with that
// incumbent and bound. The returned tour is always re-checked by
// evaluate_tour. Any size runs the same pipeline under the time limit; the
// result's prize_bound states the gap when optimality is not proven. (The
// issue's hierarchical decomposition for > 50 POIs is not implemented.)
#pragma once

#include "swarm/common/config.hpp"
#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/heuristic.hpp"
#include "swarm/groundstation/plan_result.hpp"
#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation {

struct PlannerParams {
  double time_limit_s = 60.0;        // whole solve [s]
  double relative_gap = 0.0;         // accepted relative prize gap [-]
  bool minimize_travel_time = true;  // lexicographic second objective
  bool solver_log = false;           // CBC's log on stdout
  bool use_dssr_bound = true;        // DSSR prize bound + incumbent before CBC
  HeuristicParams heuristic;
  DssrParams dssr;

  void load(const ConfigNode& node);
  void validate() const;
};

PlanResult plan_tour(const PlanningProblem& problem, const PlannerParams& params);

}  // namespace swarm::groundstation
