// A single tour [home, v1, ..., vm, home] with its earliest schedule and the
// wait / max-shift bookkeeping of Vansteenwegen et al. (2009) that makes an
// insertion feasibility check O(1). Shared by the iterated local search and
// the tour improvement phase (private to groundstation_core).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "swarm/groundstation/planning_problem.hpp"
#include "swarm/groundstation/reachability.hpp"

namespace swarm::groundstation::detail {

class Route {
 public:
  static constexpr double kInfeasible = std::numeric_limits<double>::infinity();

  Route(const PlanningProblem& p, std::vector<int> visits);

  const std::vector<int>& visits() const { return visits_; }
  bool feasible() const { return feasible_; }
  double prize() const { return prize_; }
  double travel() const { return travel_; }

  // Extra time inserting `node` before visit position `pos` (0..m) adds to
  // the arrival at the following stop, or kInfeasible when a window or the
  // deadline would break.
  double insertion_shift(int node, std::size_t pos) const;

  void insert(int node, std::size_t pos);
  void erase(std::size_t first, std::size_t count);
  // Replaces the visiting order (and reschedules).
  void assign(std::vector<int> visits);

 private:
  // Positions 0..m+1: 0 = departure from home, m+1 = return home.
  void reschedule();

  const PlanningProblem* p_;  // not owned; outlives the route
  std::vector<int> visits_;
  std::vector<double> arrival_, start_, wait_, max_shift_;
  bool feasible_ = true;
  double prize_ = 0.0;
  double travel_ = 0.0;
};

// Inserts unrouted reachable nodes with a positive prize, each time the one
// with the best prize^2 / shift ratio at its best position, until none fits.
void insert_greedily(Route& route, const PlanningProblem& p, const Reachability& reach);

}  // namespace swarm::groundstation::detail
