// Improvement phase of the hierarchical planner on a whole tour: local
// search with moves that respect the windows and the budget, then iterated
// local search from the result.
//  - 2-opt (reverse a run of visits) and or-opt (move a run of 1..3 visits,
//    optionally reversed): shorten the flight time, freeing time;
//  - insertion: add unvisited POIs by the best prize^2 / shift ratio;
//  - replacement: drop one visit for an unvisited POI of higher prize.
// Every accepted move keeps the tour feasible (checked by rescheduling) and
// is lexicographically better (prize, then flight time), so the result is
// never worse than the input.
#pragma once

#include <vector>

#include "swarm/groundstation/heuristic.hpp"
#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/reachability.hpp"

namespace swarm::groundstation {

struct ImprovementParams {
  int max_rounds = 50;     // local-search rounds over all move types [-]
  HeuristicParams search;  // the iterated local search that follows
};

// Local search to a local optimum of the moves above (at most max_rounds).
// `tour` must be feasible; an infeasible one is returned unchanged.
std::vector<int> local_search(const PlanningProblem& problem, const Reachability& reach,
                              std::vector<int> tour, int max_rounds);

// local_search, iterated_local_search from its result, local_search again.
std::vector<int> improve_tour(const PlanningProblem& problem, const Reachability& reach,
                              const std::vector<int>& tour, const ImprovementParams& params);

}  // namespace swarm::groundstation
