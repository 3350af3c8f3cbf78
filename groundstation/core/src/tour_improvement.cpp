#include "swarm/groundstation/tour_improvement.hpp"

#include <algorithm>

#include "route.hpp"

namespace swarm::groundstation {
namespace {

using detail::Route;

// Flight-time savings below this are round-off, not improvements [s].
constexpr double kMinimumSavingS = 1e-7;
// Prize gains below this are round-off [-].
constexpr double kMinimumPrizeGain = 1e-9;
// Longest run of consecutive visits that or-opt moves (Or 1976) [-].
constexpr std::size_t kMaxOrOptRun = 3;

// First-improvement 2-opt: reverses visits[i..j]. Returns true on a change.
bool two_opt(Route& route) {
  const std::vector<int> visits = route.visits();
  const std::size_t m = visits.size();
  const double travel = route.travel();
  for (std::size_t i = 0; i + 1 < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      std::vector<int> candidate = visits;
      std::reverse(candidate.begin() + static_cast<std::ptrdiff_t>(i),
                   candidate.begin() + static_cast<std::ptrdiff_t>(j) + 1);
      Route trial = route;
      trial.assign(std::move(candidate));
      if (trial.feasible() && trial.travel() < travel - kMinimumSavingS) {
        route = std::move(trial);
        return true;
      }
    }
  }
  return false;
}

// First-improvement or-opt: moves a run of 1..3 visits elsewhere, forward or
// reversed. Returns true on a change.
bool or_opt(Route& route) {
  const std::vector<int> visits = route.visits();
  const std::size_t m = visits.size();
  const double travel = route.travel();
  for (std::size_t length = 1; length <= std::min(kMaxOrOptRun, m); ++length) {
    for (std::size_t first = 0; first + length <= m; ++first) {
      std::vector<int> run(visits.begin() + static_cast<std::ptrdiff_t>(first),
                           visits.begin() + static_cast<std::ptrdiff_t>(first + length));
      std::vector<int> rest = visits;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(first),
                 rest.begin() + static_cast<std::ptrdiff_t>(first + length));
      for (std::size_t pos = 0; pos <= rest.size(); ++pos) {
        if (pos == first) continue;  // the unchanged tour (forward case)
        for (bool reversed : {false, true}) {
          if (reversed && length == 1) continue;
          std::vector<int> candidate = rest;
          if (reversed) {
            candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(pos), run.rbegin(),
                             run.rend());
          } else {
            candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(pos), run.begin(),
                             run.end());
          }
          Route trial = route;
          trial.assign(std::move(candidate));
          if (trial.feasible() && trial.travel() < travel - kMinimumSavingS) {
            route = std::move(trial);
            return true;
          }
        }
      }
    }
  }
  return false;
}

// Best replacement of one visit by an unvisited POI of higher prize (at the
// cheapest feasible position). Returns true on a change.
bool replace_one(Route& route, const PlanningProblem& p, const Reachability& reach) {
  const int n = p.node_count();
  std::vector<bool> routed(n, false);
  for (int v : route.visits()) routed[v] = true;
  double best_gain = 0.0;
  double best_shift = Route::kInfeasible;
  std::size_t best_removed = 0;
  int best_node = -1;
  std::size_t best_pos = 0;
  for (std::size_t k = 0; k < route.visits().size(); ++k) {
    const int removed = route.visits()[k];
    Route without = route;
    without.erase(k, 1);
    // Without the triangle inequality a removal can delay later visits.
    if (!without.feasible()) continue;
    for (int node = 1; node < n; ++node) {
      if (routed[node] || !reach.reachable[node]) continue;
      const double gain = p.prize[node] - p.prize[removed];
      if (gain <= kMinimumPrizeGain || gain < best_gain - kMinimumPrizeGain) continue;
      for (std::size_t pos = 0; pos <= without.visits().size(); ++pos) {
        const double shift = without.insertion_shift(node, pos);
        if (shift == Route::kInfeasible) continue;
        const bool better = gain > best_gain + kMinimumPrizeGain ||
                            (gain >= best_gain - kMinimumPrizeGain && shift < best_shift);
        if (better) {
          best_gain = gain;
          best_shift = shift;
          best_removed = k;
          best_node = node;
          best_pos = pos;
        }
      }
    }
  }
  if (best_node < 0) return false;
  route.erase(best_removed, 1);
  route.insert(best_node, best_pos);
  return true;
}

}  // namespace

std::vector<int> local_search(const PlanningProblem& problem, const Reachability& reach,
                              std::vector<int> tour, int max_rounds) {
  Route route(problem, tour);
  if (!route.feasible()) return tour;
  for (int round = 0; round < max_rounds; ++round) {
    bool changed = false;
    while (two_opt(route) || or_opt(route)) changed = true;
    const std::size_t before = route.visits().size();
    detail::insert_greedily(route, problem, reach);
    changed = changed || route.visits().size() != before;
    if (replace_one(route, problem, reach)) changed = true;
    if (!changed) break;
  }
  return route.visits();
}

std::vector<int> improve_tour(const PlanningProblem& problem, const Reachability& reach,
                              const std::vector<int>& tour, const ImprovementParams& params) {
  std::vector<int> best = local_search(problem, reach, tour, params.max_rounds);
  best = iterated_local_search(problem, reach, params.search, best);
  return local_search(problem, reach, std::move(best), params.max_rounds);
}

}  // namespace swarm::groundstation
