// The prize-collecting TSP with time windows as a MILP solved by CBC
// (through its C++ library: OsiClpSolverInterface + CbcModel driven by
// CbcMain1, which adds CBC's preprocessing, cut generators and heuristics).
//
// Variables: y_i (visit POI i), x_ij (fly leg i -> j) for the arcs that
// survive reachability analysis, T_i (start of service at i) bounded by the
// tightened windows. Constraints:
//   - at most one departure from home, as many returns as departures;
//   - in-degree = out-degree = y_i for each POI;
//   - time propagation T_j >= T_i + s_i + t_ij - M_ij (1 - x_ij) with the
//     smallest valid M_ij = latest_i + s_i + t_ij - earliest_j per arc
//     (omitted where it can never bind); the same for legs from and to home;
//   - duration knapsack: sum (s_i + t_ij) x_ij <= deadline - start;
//   - 2-cycle cuts x_ij + x_ji <= y_i and incompatibility cuts y_i + y_j <= 1
//     for pairs that no feasible tour can hold together;
//   - optional prize cap sum p_i y_i <= bound (from an external relaxation).
//
// Lexicographic objective in two CBC runs: (1) maximize sum p_i y_i; (2) when
// (1) is proven optimal, fix sum p_i y_i >= P* and minimize the flight time
// sum t_ij x_ij, warm-started from the phase-1 tour. No weights are mixed, so
// neither objective's scale can distort the other.
#pragma once

#include <optional>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/reachability.hpp"

namespace swarm::groundstation {

struct MilpParams {
  double time_limit_s = 60.0;  // both phases together [s]
  // CBC's branch-and-bound node limit per phase (its maxNodes; 0: none) [-].
  // Unlike the time limit it ends the search at the same point on every
  // machine.
  int max_nodes = 0;
  double relative_gap = 0.0;         // CBC's allowed relative gap [-]
  bool minimize_travel_time = true;  // run phase 2
  bool log = false;                  // CBC's own log on stdout
};

struct MilpPhaseOutcome {
  bool has_solution = false;
  std::vector<int> tour;   // node indices, visiting order
  double objective = 0.0;  // phase 1: prize; phase 2: flight time
  double bound = 0.0;      // phase 1: prize upper bound; phase 2: travel lower bound
  bool proven_optimal = false;
  double seconds = 0.0;
};

struct MilpOutcome {
  MilpPhaseOutcome prize_phase;
  std::optional<MilpPhaseOutcome> travel_phase;
  std::vector<int> tour;  // the final tour (best of both phases)
};

// `incumbent` (feasible, may be empty) seeds CBC's search. `prize_cap`, when
// set, must be a valid upper bound on the optimal prize.
MilpOutcome solve_milp(const PlanningProblem& problem, const Reachability& reach,
                       const std::vector<int>& incumbent, const MilpParams& params,
                       std::optional<double> prize_cap = std::nullopt);

// The LP relaxation of the phase-1 model (Clp's simplex, no cuts, no
// clock): a valid upper bound on the prize, used as the global bound of the
// hierarchical planner on problems too large to solve exactly. With
// `prize_cap` the cap row is part of the relaxation. nullopt when the LP does
// not solve to optimality.
std::optional<double> lp_prize_bound(const PlanningProblem& problem, const Reachability& reach,
                                     std::optional<double> prize_cap = std::nullopt);

}  // namespace swarm::groundstation
