// Iterated local search for the orienteering problem with time windows
// (Vansteenwegen, Souffriau, Vanden Berghe, Van Oudheusden, "Iterated local
// search for the team orienteering problem with time windows", Computers &
// OR 36(12), 2009): cheapest-ratio insertion with O(1) feasibility checks
// (wait / max-shift bookkeeping) alternated with a shake that removes runs of
// consecutive visits. It gives the MILP its initial incumbent.
#pragma once

#include <cstdint>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/reachability.hpp"

namespace swarm::groundstation {

struct HeuristicParams {
  int iterations = 4000;         // shake + insert rounds [-]
  int max_no_improvement = 600;  // stop after this many rounds without a better tour [-]
  std::uint64_t seed = 1;        // seeds the random part of the shake
};

// Best tour found (node indices 1..n in visiting order), always feasible by
// evaluate_tour. Ranks tours by prize, then by lower flight time.
std::vector<int> iterated_local_search(const PlanningProblem& problem, const Reachability& reach,
                                       const HeuristicParams& params);
// The same search started from `initial` (node indices in visiting order);
// an infeasible `initial` is replaced by the empty tour. The result is never
// worse than `initial` when that is feasible.
std::vector<int> iterated_local_search(const PlanningProblem& problem, const Reachability& reach,
                                       const HeuristicParams& params,
                                       const std::vector<int>& initial);

// True when tour `a` (prize, flight time) is lexicographically better than `b`.
bool lexicographically_better(double prize_a, double travel_a, double prize_b, double travel_b);

}  // namespace swarm::groundstation
