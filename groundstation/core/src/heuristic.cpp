#include "swarm/groundstation/heuristic.hpp"

#include <algorithm>
#include <random>

#include "route.hpp"
#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

// Prize differences below this are ties [-].
constexpr double kPrizeTieTolerance = 1e-9;
// Travel-time differences below this are ties [s].
constexpr double kTravelTieToleranceS = 1e-9;
// Probability that a shake removes a random run instead of the systematic one;
// the random share keeps the search from cycling through the same shakes.
constexpr double kRandomShakeProbability = 0.3;
// Rounds without improvement after which the search jumps back to the best
// tour found, so that it keeps exploring near it [-].
constexpr int kRestartFromBestEvery = 50;

}  // namespace

namespace detail {

// Inserts unrouted nodes by best prize^2 / shift until none fits.
void insert_greedily(Route& route, const PlanningProblem& p, const Reachability& reach) {
  const int n = p.node_count();
  std::vector<bool> routed(n, false);
  for (int v : route.visits()) routed[v] = true;
  for (;;) {
    double best_ratio = -1.0;
    int best_node = -1;
    std::size_t best_pos = 0;
    for (int node = 1; node < n; ++node) {
      if (routed[node] || !reach.reachable[node] || p.prize[node] <= 0.0) continue;
      for (std::size_t pos = 0; pos <= route.visits().size(); ++pos) {
        const double shift = route.insertion_shift(node, pos);
        if (shift == Route::kInfeasible) continue;
        const double ratio = p.prize[node] * p.prize[node] / std::max(shift, kMinimumLegS);
        if (ratio > best_ratio) {
          best_ratio = ratio;
          best_node = node;
          best_pos = pos;
        }
      }
    }
    if (best_node < 0) return;
    route.insert(best_node, best_pos);
    routed[best_node] = true;
  }
}

}  // namespace detail

bool lexicographically_better(double prize_a, double travel_a, double prize_b, double travel_b) {
  if (prize_a > prize_b + kPrizeTieTolerance) return true;
  if (prize_a < prize_b - kPrizeTieTolerance) return false;
  return travel_a < travel_b - kTravelTieToleranceS;
}

std::vector<int> iterated_local_search(const PlanningProblem& problem, const Reachability& reach,
                                       const HeuristicParams& params) {
  return iterated_local_search(problem, reach, params, {});
}

std::vector<int> iterated_local_search(const PlanningProblem& problem, const Reachability& reach,
                                       const HeuristicParams& params,
                                       const std::vector<int>& initial) {
  using detail::Route;
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Route current(problem, initial);
  if (!current.feasible()) current.assign({});
  detail::insert_greedily(current, problem, reach);
  Route best = current;
  std::size_t shake_start = 0;
  std::size_t shake_length = 1;
  int since_improvement = 0;
  for (int it = 0; it < params.iterations && since_improvement < params.max_no_improvement; ++it) {
    const std::size_t m = current.visits().size();
    if (m > 0) {
      std::size_t first = shake_start % m;
      std::size_t count = std::min(shake_length, m - first);
      if (unit(rng) < kRandomShakeProbability) {
        first = std::uniform_int_distribution<std::size_t>(0, m - 1)(rng);
        count = std::min<std::size_t>(1 + rng() % std::max<std::size_t>(1, m / 2), m - first);
      }
      Route shaken = current;
      shaken.erase(first, count);
      // Without the triangle inequality a removal can delay later visits;
      // such shakes are skipped.
      if (shaken.feasible()) current = shaken;
      shake_start = first + count;
      ++shake_length;
      if (shake_length > std::max<std::size_t>(1, m / 2)) shake_length = 1;
    }
    detail::insert_greedily(current, problem, reach);
    if (lexicographically_better(current.prize(), current.travel(), best.prize(), best.travel())) {
      best = current;
      since_improvement = 0;
      shake_length = 1;
    } else {
      ++since_improvement;
      // Restart from the best tour now and then so the search stays near it.
      if (since_improvement % kRestartFromBestEvery == 0) current = best;
    }
  }
  return best.visits();
}

}  // namespace swarm::groundstation
