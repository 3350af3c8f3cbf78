// Hierarchical decomposition for POI sets too large for the exact MILP
// (cluster, route the clusters, solve within, then improve; the report
// gives the gap to the best bound):
//  1. cluster the POIs in space and time (clustering.hpp);
//  2. route the clusters: the order of least medoid-to-medoid flight time
//     plus a penalty for going back in time (exact by dynamic programming
//     over subsets for up to kMaxExactClusterRoute clusters, else by window
//     centre);
//  3. solve within each cluster, in that order, with the exact planner
//     (reachability, ILS, DSSR, MILP; a CBC node budget per sub-problem,
//     so that the plan does not depend on the machine's speed). The
//     sub-problem starts where the tour so far ends, at its departure time,
//     and ends anywhere ("free end"); each POI's window is closed early
//     enough to still reach home by the deadline, so the concatenation is
//     always feasible. Each cluster gets either all the time its windows
//     allow, or a share of the remaining time proportional to its prize; both
//     tours are built and the better is kept;
//  4. improve the whole tour (tour_improvement.hpp);
//  5. bound: the DSSR relaxation of the full problem (label budget; its
//     best elementary tour replaces ours when
//     better) and the LP relaxation of the full MILP; the smaller is
//     reported. Neither depends on the clock. (CBC's root node under a time
//     limit was tried for a stronger bound; the process crashed with a
//     segmentation fault in that step on 2 of 6 runs on a loaded machine,
//     undiagnosed, so it is not used.)
// The result is optimal only when the bound closes the prize gap (and, with
// the lexicographic objective, never for the travel time: it is not proven).
#pragma once

#include <cstdint>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/clustering.hpp"
#include "swarm/groundstation/dssr_bound.hpp"
#include "swarm/groundstation/plan_result.hpp"
#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/tour_improvement.hpp"

namespace swarm::groundstation {

struct PlannerParams;

// Largest number of clusters routed exactly (2^k * k^2 work) [-].
inline constexpr int kMaxExactClusterRoute = 12;

struct HierarchicalParams {
  ClusteringParams clustering;
  // Seconds of going back in time (window centres) charged like one second
  // of flight when routing the clusters [-].
  double time_order_weight = 1.0;
  // CBC branch-and-bound nodes per MILP phase of a cluster sub-problem [-].
  // The sub-problems' budget: ILS iterations and DSSR labels are counts
  // too, so the tour is the same on every machine as long as no wall limit
  // is reached. 2000 is far above what the 25-POI sub-problems of the random
  // test instances need with the DSSR bound on (20 nodes prove all of them),
  // so it ends only unusually hard sub-problems, which keep their ILS/DSSR
  // incumbent or CBC's best tour so far.
  int subproblem_max_nodes = 2'000;
  // Wall-clock guard per cluster sub-problem, never reached when the node
  // budget ends the search first [s].
  double subproblem_time_limit_s = 10.0;
  bool use_lp_bound = true;  // LP relaxation of the full MILP as a bound
  // DSSR on the full problem: a smaller label budget than the exact
  // method's, since large instances with wide windows rarely complete a pass
  // and a pass that does not complete proves nothing.
  DssrParams bound_dssr{50'000, 10};
  // DSSR inside each sub-problem (instead of the exact method's budget):
  // with wide windows a 25-POI sub-problem can exhaust 1.5 M labels per
  // pass for nothing, and there are two sub-problems per cluster.
  DssrParams subproblem_dssr{100'000, 20};
  ImprovementParams improvement;

  // Keys: max_cluster_pois, window_weight, time_order_weight,
  // subproblem_max_nodes, subproblem_time_limit_s, use_lp_bound, bound_labels_per_pass,
  // bound_max_passes, subproblem_labels_per_pass, subproblem_max_passes, seed,
  // improvement_rounds, ils_iterations, ils_max_no_improvement.
  void load(const ConfigNode& node);
  void validate() const;
};

// The order in which the clusters are visited (indices into `clusters`).
std::vector<int> route_clusters(const PlanningProblem& problem, const Reachability& reach,
                                const std::vector<std::vector<int>>& clusters,
                                const HierarchicalParams& params);

// Steps 1-5. params.time_limit_s is a last guard: near it the sub-problems'
// wall limits shrink to the time left (at least half a second each);
// a sub-problem already started runs to its own limit. Uses
// params.hierarchical, and
// params.heuristic for the sub-problems;
// params.minimize_travel_time applies to the sub-problems.
PlanResult plan_hierarchical(const PlanningProblem& problem, const PlannerParams& params);

}  // namespace swarm::groundstation
