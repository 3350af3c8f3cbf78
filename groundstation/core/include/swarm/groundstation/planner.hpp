// Entry point of mission planning.
//
// Exact method: reachability analysis (window tightening, arc elimination),
// an iterated-local-search incumbent, the DSSR prize bound (which often
// proves the optimum), then the MILP through CBC with that incumbent and
// bound, all under the time limit; the result's prize_bound states the gap
// when optimality is not proven.
// Hierarchical method (hierarchical_planner.hpp): clusters, routes the
// clusters, solves each with the exact method, improves the whole tour and
// reports the gap to the best global bound.
// `auto` (the default) takes the exact method up to
// hierarchical_threshold_pois POIs and the hierarchical one above. Every
// returned tour is re-checked by evaluate_tour.
#pragma once

#include <string>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/heuristic.hpp"
#include "swarm/groundstation/hierarchical_planner.hpp"
#include "swarm/groundstation/plan_result.hpp"
#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation {

enum class PlanningMethod { kAuto, kExact, kHierarchical };

// "auto", "exact", "hierarchical"; throws ConfigError naming `what` otherwise.
PlanningMethod parse_planning_method(const std::string& name, const std::string& what);
const char* planning_method_name(PlanningMethod method);

struct PlannerParams {
  double time_limit_s = 60.0;  // whole solve [s]
  // CBC's node limit per MILP phase (MilpParams::max_nodes; 0: none) [-].
  int milp_max_nodes = 0;
  double relative_gap = 0.0;         // accepted relative prize gap [-]
  bool minimize_travel_time = true;  // lexicographic second objective
  bool solver_log = false;           // CBC's log on stdout
  bool use_dssr_bound = true;        // DSSR prize bound + incumbent before CBC
  PlanningMethod method = PlanningMethod::kAuto;
  // Issue 7: exact for up to 50 POIs, hierarchical above (auto only) [-].
  int hierarchical_threshold_pois = 50;
  bool progress_log = true;  // phase summaries through spdlog (info)
  HeuristicParams heuristic;
  DssrParams dssr;
  HierarchicalParams hierarchical;

  // Keys: time_limit_s, milp_max_nodes, relative_gap, minimize_travel_time, solver_log,
  // use_dssr_bound, method, hierarchical_threshold_pois, progress_log,
  // heuristic {iterations, max_no_improvement, seed}, hierarchical {...}.
  void load(const ConfigNode& node);
  void validate() const;
};

// (bound - prize) / bound, clamped at 0; 0 when the bound is 0 [-].
double relative_prize_gap(double prize, double bound);

// The method plan_tour uses for `problem` under `params`.
PlanningMethod resolve_method(const PlanningProblem& problem, const PlannerParams& params);

// Dispatches on resolve_method.
PlanResult plan_tour(const PlanningProblem& problem, const PlannerParams& params);

// The exact method, whatever params.method says.
PlanResult plan_exact(const PlanningProblem& problem, const PlannerParams& params);

}  // namespace swarm::groundstation
