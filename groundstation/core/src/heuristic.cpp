#include "swarm/groundstation/heuristic.hpp"

#include <algorithm>
#include <limits>
#include <random>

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

// A route [0, v1, ..., vm, 0] with its earliest schedule and, per position,
// how much later service could start without breaking any later window.
class Route {
 public:
  Route(const PlanningProblem& p, std::vector<int> visits) : p_(&p), visits_(std::move(visits)) {
    reschedule();
  }

  const std::vector<int>& visits() const { return visits_; }
  bool feasible() const { return feasible_; }
  double prize() const { return prize_; }
  double travel() const { return travel_; }

  // Extra time (>= 0 usually) inserting `node` before visit position `pos`
  // (0..m) adds, or +inf if infeasible.
  double insertion_shift(int node, std::size_t pos) const {
    const int before = pos == 0 ? 0 : visits_[pos - 1];
    const int after = pos == visits_.size() ? 0 : visits_[pos];
    const double depart_before = start_[pos] + p_->service_s[before];
    const double arrival = depart_before + p_->travel_s(before, node);
    const double start = std::max(arrival, p_->open_s[node]);
    if (start > p_->close_s[node]) return kInf;
    const double new_arrival_after = start + p_->service_s[node] + p_->travel_s(node, after);
    const double shift = new_arrival_after - arrival_[pos + 1];
    if (shift > wait_[pos + 1] + max_shift_[pos + 1]) return kInf;
    return shift;
  }

  void insert(int node, std::size_t pos) {
    visits_.insert(visits_.begin() + static_cast<std::ptrdiff_t>(pos), node);
    reschedule();
  }
  void erase(std::size_t first, std::size_t count) {
    const auto begin = visits_.begin() + static_cast<std::ptrdiff_t>(first);
    visits_.erase(begin, begin + static_cast<std::ptrdiff_t>(count));
    reschedule();
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Positions 0..m+1: 0 = departure from home, m+1 = return home.
  void reschedule() {
    const std::size_t m = visits_.size();
    arrival_.assign(m + 2, 0.0);
    start_.assign(m + 2, 0.0);
    wait_.assign(m + 2, 0.0);
    max_shift_.assign(m + 2, 0.0);
    start_[0] = arrival_[0] = p_->start_time_s;
    feasible_ = true;
    prize_ = 0.0;
    travel_ = 0.0;
    int previous = 0;
    for (std::size_t k = 1; k <= m + 1; ++k) {
      const int node = k <= m ? visits_[k - 1] : 0;
      const double leg = p_->travel_s(previous, node);
      travel_ += leg;
      arrival_[k] = start_[k - 1] + p_->service_s[previous] + leg;
      if (k <= m) {
        start_[k] = std::max(arrival_[k], p_->open_s[node]);
        wait_[k] = start_[k] - arrival_[k];
        if (start_[k] > p_->close_s[node]) feasible_ = false;
        prize_ += p_->prize[node];
      } else {
        start_[k] = arrival_[k];
        if (arrival_[k] > p_->deadline_s) feasible_ = false;
      }
      previous = node;
    }
    if (m == 0) travel_ = 0.0;  // staying home flies nothing
    max_shift_[m + 1] = p_->deadline_s - arrival_[m + 1];
    for (std::size_t k = m; k >= 1; --k) {
      const int node = visits_[k - 1];
      max_shift_[k] = std::min(p_->close_s[node] - start_[k], wait_[k + 1] + max_shift_[k + 1]);
    }
  }

  const PlanningProblem* p_;  // not owned; outlives the route
  std::vector<int> visits_;
  std::vector<double> arrival_, start_, wait_, max_shift_;
  bool feasible_ = true;
  double prize_ = 0.0;
  double travel_ = 0.0;
};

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
        if (shift == std::numeric_limits<double>::infinity()) continue;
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

}  // namespace

bool lexicographically_better(double prize_a, double travel_a, double prize_b, double travel_b) {
  if (prize_a > prize_b + kPrizeTieTolerance) return true;
  if (prize_a < prize_b - kPrizeTieTolerance) return false;
  return travel_a < travel_b - kTravelTieToleranceS;
}

std::vector<int> iterated_local_search(const PlanningProblem& problem, const Reachability& reach,
                                       const HeuristicParams& params) {
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Route current(problem, {});
  insert_greedily(current, problem, reach);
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
    insert_greedily(current, problem, reach);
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
