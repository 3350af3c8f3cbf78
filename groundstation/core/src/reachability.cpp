#include "swarm/groundstation/reachability.hpp"

#include <algorithm>
#include <limits>

#include "swarm/groundstation/tour_evaluation.hpp"

namespace swarm::groundstation {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Fixed-point passes of window tightening; each pass is O(n^2) and the
// bounds settle in a handful of passes on every instance seen.
constexpr int kMaxTighteningPasses = 20;

}  // namespace

bool Reachability::compatible(int i, int j) const {
  return earliest_s[i] + min_delay_s(i, j) <= latest_s[j] + kScheduleToleranceS ||
         earliest_s[j] + min_delay_s(j, i) <= latest_s[i] + kScheduleToleranceS;
}

Reachability analyse_reachability(const PlanningProblem& p) {
  const int n = p.node_count();
  Reachability r;
  r.earliest_s.assign(n, 0.0);
  r.latest_s.assign(n, 0.0);
  r.reachable.assign(n, true);
  r.arc.assign(n, std::vector<bool>(n, false));
  for (int i = 1; i < n; ++i) {
    r.earliest_s[i] = p.open_s[i];
    r.latest_s[i] = p.close_s[i];
  }
  r.earliest_s[0] = p.start_time_s;
  r.latest_s[0] = p.deadline_s;

  auto arc_possible = [&](int i, int j) {
    if (i == j || !r.reachable[i] || !r.reachable[j]) return false;
    if (i == 0 && j == 0) return false;
    return r.earliest_s[i] + Reachability::leg_cost(p, i, j) <= r.latest_s[j] + kScheduleToleranceS;
  };

  for (int pass = 0; pass < kMaxTighteningPasses; ++pass) {
    bool changed = false;
    for (int j = 1; j < n; ++j) {
      if (!r.reachable[j]) continue;
      // Earliest start: the best predecessor (home included).
      double best_arrival = kInfinity;
      for (int i = 0; i < n; ++i) {
        if (arc_possible(i, j)) {
          best_arrival = std::min(best_arrival, r.earliest_s[i] + Reachability::leg_cost(p, i, j));
        }
      }
      // Latest start: the most permissive successor (home included).
      double best_latest = -kInfinity;
      for (int k = 0; k < n; ++k) {
        if (arc_possible(j, k)) {
          best_latest = std::max(best_latest, r.latest_s[k] - Reachability::leg_cost(p, j, k));
        }
      }
      const double new_earliest = std::max(r.earliest_s[j], best_arrival);
      const double new_latest = std::min(r.latest_s[j], best_latest);
      if (new_earliest > r.earliest_s[j] || new_latest < r.latest_s[j]) changed = true;
      r.earliest_s[j] = new_earliest;
      r.latest_s[j] = new_latest;
      if (!(r.earliest_s[j] <= r.latest_s[j] + kScheduleToleranceS)) {
        r.reachable[j] = false;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) r.arc[i][j] = arc_possible(i, j);
  }

  // Minimum delays between service starts over surviving arcs (Floyd-Warshall
  // on leg costs); a lower bound because waiting only adds time.
  r.min_delay_s = Eigen::MatrixXd::Constant(n, n, kInfinity);
  for (int i = 0; i < n; ++i) {
    r.min_delay_s(i, i) = 0.0;
    for (int j = 0; j < n; ++j) {
      if (r.arc[i][j]) {
        r.min_delay_s(i, j) = std::max(Reachability::leg_cost(p, i, j), kMinimumLegS);
      }
    }
  }
  for (int k = 1; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      const double ik = r.min_delay_s(i, k);
      if (ik == kInfinity) continue;
      for (int j = 0; j < n; ++j) {
        r.min_delay_s(i, j) = std::min(r.min_delay_s(i, j), ik + r.min_delay_s(k, j));
      }
    }
  }
  return r;
}

}  // namespace swarm::groundstation
