// Entry point of mission planning.
//
// Exact method: reachability analysis (window tightening, arc elimination),
// an iterated-local-search incumbent, the DSSR prize bound (which often
// proves the optimum; its passes stop at the time limit), then, up to
// milp_max_pois POIs and when the relaxation ended before the time limit,
// the MILP through CBC with that incumbent and bound under the remaining
// time; the result's prize_bound states the gap when optimality is not
// proven.
// Heuristic method: iterated local search from several seeds, each polished
// by local search, then the DSSR relaxation under a small label budget as
// the bound (its best elementary tour replaces ours when better, and it
// often proves the optimum). Every budget is a count, so the tour does not
// depend on the machine's load.
// Hierarchical method (hierarchical_planner.hpp): clusters, routes the
// clusters, solves each with the exact method, improves the whole tour and
// reports the gap to the best global bound.
// `auto` (the default) takes the exact method up to exact_threshold_pois
// POIs and the heuristic one above. Every returned tour is re-checked by
// evaluate_tour.
#pragma once

#include <string>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/heuristic.hpp"
#include "swarm/groundstation/hierarchical_planner.hpp"
#include "swarm/groundstation/plan_result.hpp"
#include "swarm/groundstation/planning_problem.hpp"

namespace swarm::groundstation {

enum class PlanningMethod { kAuto, kExact, kHeuristic, kHierarchical };

// "auto", "exact", "heuristic", "hierarchical"; throws ConfigError naming
// `what` otherwise.
PlanningMethod parse_planning_method(const std::string& name, const std::string& what);
const char* planning_method_name(PlanningMethod method);

// Budgets of the heuristic method.
struct HeuristicMethodParams {
  int restarts = 4;             // ILS runs, seeds seed, seed+1, ... [-]
  int improvement_rounds = 50;  // local-search rounds after each run [-]
  // The bound: the relaxation under a work budget of 1.5 * 10^8 label
  // comparisons, about a second on the reference machine, and the beam pass
  // under as much again; it completes (and proves the optimum) on most
  // 100-POI benchmark instances and stops without a bound from its passes
  // on the hardest ones.
  DssrParams bound_dssr{400'000, 40, 3'000'000, 150'000'000, true, 200};
  // The budgets above (ILS iterations and rounds without improvement, the
  // relaxation's work) are for problems of up to this many POIs; a larger
  // problem gets each scaled by reference_pois / POIs, since a round of each
  // costs more with more POIs (about 1.1 s of processor time for the four
  // ILS runs alone on 288 POIs unscaled, groundstation/README.md) [-].
  int reference_pois = 100;
};

struct PlannerParams {
  // Whole solve [s]. The exact method settles every Solomon 50-customer
  // instance in 0.12 s at most, and the heuristic a 100-POI one in about a
  // second (groundstation/README.md); the limit guards the CBC fallback.
  double time_limit_s = 10.0;
  // CBC's node limit per MILP phase (MilpParams::max_nodes; 0: none) [-].
  int milp_max_nodes = 0;
  double relative_gap = 0.0;         // accepted relative prize gap [-]
  bool minimize_travel_time = true;  // lexicographic second objective
  bool solver_log = false;           // CBC's log on stdout
  bool use_dssr_bound = true;        // DSSR prize bound + incumbent before CBC
  PlanningMethod method = PlanningMethod::kAuto;
  // auto: exact for up to this many POIs, heuristic above [-]. The exact
  // method proves all 29 Solomon 50-customer instances within seconds
  // (groundstation/README.md) and most 100-customer ones, but not all
  // within a minute.
  int exact_threshold_pois = 50;
  // The exact method runs CBC (prize and travel-time phases) on problems of
  // at most this many POIs; above, it returns the relaxation's tour and
  // bound. On 144-288 POIs CBC overran its time limit by up to 2.5 times,
  // once crashed in its cut library and once ran 400 s on a 10 s limit,
  // without improving on the relaxation (groundstation/README.md) [-].
  int milp_max_pois = 127;
  bool progress_log = true;  // phase summaries through spdlog (info)
  HeuristicParams heuristic;
  HeuristicMethodParams heuristic_method;
  DssrParams dssr;
  HierarchicalParams hierarchical;

  // Keys: time_limit_s, milp_max_nodes, relative_gap, minimize_travel_time, solver_log,
  // use_dssr_bound, method, exact_threshold_pois, milp_max_pois, progress_log,
  // heuristic {iterations, max_no_improvement, seed, restarts,
  // improvement_rounds, bound_labels_per_pass, bound_max_labels,
  // bound_max_work, reference_pois},
  // dssr {labels_per_pass, max_passes, max_labels}, hierarchical {...}.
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

// The heuristic method, whatever params.method says.
PlanResult plan_heuristic(const PlanningProblem& problem, const PlannerParams& params);

}  // namespace swarm::groundstation
